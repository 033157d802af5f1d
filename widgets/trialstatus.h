#pragma once

#include "core/experiment/livetrace.h"

#include <QLabel>

namespace bebal {

/// The live trial's figures for the status bar: simulated time, blocks delivered
/// (NR_OF_BLOCKS_DROPPED), collisions and the fitness the experiment's FITNESS gives for the
/// trial so far (what the evaluator would score if the trial ended now). Fed by the session's
/// traces; the tooltip names the expression and every metric it reads.
class TrialStatus : public QLabel {
    Q_OBJECT
public:
    explicit TrialStatus(QWidget* parent = nullptr);

    /// The text for `trace` (what the label shows).
    [[nodiscard]] static QString format(const LiveTrace& trace);
    /// The fitness as shown: "133.3", "inf", "nan".
    [[nodiscard]] static QString fitnessText(double fitness);

public Q_SLOTS:
    void setTrace(const bebal::LiveTrace& trace);
    /// No trial: empty.
    void clear();
};

} // namespace bebal
