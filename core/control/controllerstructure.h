#pragma once

#include <QString>

#include <memory>
#include <span>
#include <vector>

namespace bebal {

class BehaviourDocument;
class Program;

/// The structure genes of an experiment (ORDER_GENES, SWITCH_GENES) resolved against its
/// behaviours file, and how a genome's values for them change the controller. The genome part
/// it reads is `order.size()` ranks, then `switches.size()` switches (docs/experiments.md
/// "Evolving the structure"). Immutable once built; apply() is thread-safe.
struct ControllerStructure {
    /// One SWITCH_GENES entry.
    struct Switch {
        int behaviour = -1; ///< index into the program's (= the document's) behaviours
        int condition = -1; ///< 0-based condition of that behaviour, -1 = the whole behaviour
    };
    std::vector<int> order;       ///< ORDER_GENES: candidate behaviour indices, as listed
    std::vector<Switch> switches; ///< SWITCH_GENES, as listed

    /// No structure genes: apply() would change nothing.
    [[nodiscard]] bool empty() const { return order.empty() && switches.empty(); }
    /// How many genome values it reads.
    [[nodiscard]] std::size_t size() const { return order.size() + switches.size(); }

    /// The ORDER_GENES behaviours sorted by their ranks (`genes[0 … order.size())`, lowest rank
    /// = highest priority; equal ranks keep the listing order).
    [[nodiscard]] std::vector<int> rankedOrder(std::span<const double> genes) const;
    /// True if switch `k` is on: its genome value is ≥ 0.5.
    [[nodiscard]] bool isOn(std::span<const double> genes, std::size_t k) const;

    /// The structure in words, behaviour names from `program`: "order: wander > avoid_left;
    /// off: avoid_front, wander/2" (the off part only if something is off).
    [[nodiscard]] QString describe(const Program& program, std::span<const double> genes) const;

    /// `base` with the structure of `genes` (this structure's part of a genome): the ORDER_GENES
    /// behaviours take the priority slots they hold in the file, in rankedOrder(); a behaviour
    /// switched off no longer competes (it still runs when another calls it); a condition switched
    /// off is dropped, and a candidate whose conditions are all off always holds.
    [[nodiscard]] std::shared_ptr<const Program> apply(const Program& base, std::span<const double> genes) const;
    /// The behaviours file of that controller (best.xml): behaviours reordered the same way; a
    /// behaviour switched off is removed, or, if another behaviour calls it, kept without its
    /// conditions (a procedure); a condition switched off is removed, and a behaviour whose
    /// conditions are all off gets one that always holds (simulated time > -1 s).
    [[nodiscard]] BehaviourDocument apply(const BehaviourDocument& document, std::span<const double> genes) const;
};

} // namespace bebal
