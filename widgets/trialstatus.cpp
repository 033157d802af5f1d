#include "widgets/trialstatus.h"

#include <cmath>

namespace bebal {

TrialStatus::TrialStatus(QWidget* parent) : QLabel(parent)
{
    setObjectName(QStringLiteral("trialStatus"));
    setTextFormat(Qt::PlainText);
    setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("0000.0 s · blocks delivered: 00 · collisions: 000 · fitness: 00000.00")));
}

QString TrialStatus::fitnessText(double fitness)
{
    if (std::isnan(fitness))
        return QStringLiteral("nan");
    if (std::isinf(fitness))
        return fitness > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
    return QString::number(fitness, 'g', 6);
}

QString TrialStatus::format(const LiveTrace& trace)
{
    QString text = tr("%1 s · blocks delivered: %2 · collisions: %3")
                       .arg(trace.time, 0, 'f', 1)
                       .arg(trace.metrics.blocksDropped)
                       .arg(trace.metrics.collisions);
    if (trace.hasFitness)
        text += tr(" · fitness: %1").arg(fitnessText(trace.fitness));
    return text;
}

void TrialStatus::setTrace(const LiveTrace& trace)
{
    acquireQueuedCopy(trace); // it may come from the session's thread
    const QString text = format(trace);
    if (text != this->text())
        setText(text);
    const QString tip = trace.hasFitness
        ? tr("Simulated time, blocks delivered (NR_OF_BLOCKS_DROPPED), collisions (COLLISIONS) and what FITNESS %1 gives for the "
             "trial so far: the evolution's score if the trial ended now. Distance travelled: %2 m.")
              .arg(trace.fitnessExpression)
              .arg(trace.metrics.distance, 0, 'f', 2)
        : tr("Simulated time, blocks delivered (NR_OF_BLOCKS_DROPPED) and collisions (COLLISIONS); the project has no "
             "experiment FITNESS to show. Distance travelled: %1 m.")
              .arg(trace.metrics.distance, 0, 'f', 2);
    if (tip != toolTip())
        setToolTip(tip);
}

void TrialStatus::clear()
{
    QLabel::clear();
    setToolTip(QString());
}

} // namespace bebal
