#include "core/formats/nearestname.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace bebal {

int editDistance(const QString& a, const QString& b)
{
    const QString x = a.toLower();
    const QString y = b.toLower();
    std::vector<int> prev(static_cast<size_t>(y.size()) + 1);
    std::vector<int> cur(prev.size());
    for (size_t j = 0; j < prev.size(); ++j)
        prev[j] = static_cast<int>(j);
    for (qsizetype i = 1; i <= x.size(); ++i) {
        cur[0] = static_cast<int>(i);
        for (qsizetype j = 1; j <= y.size(); ++j) {
            const int substitution = prev[static_cast<size_t>(j - 1)] + (x[i - 1] == y[j - 1] ? 0 : 1);
            cur[static_cast<size_t>(j)] = std::min({prev[static_cast<size_t>(j)] + 1,
                                                    cur[static_cast<size_t>(j - 1)] + 1, substitution});
        }
        std::swap(prev, cur);
    }
    return prev.back();
}

QString nearestName(const QString& name, const QStringList& candidates)
{
    QString best;
    int bestDistance = std::numeric_limits<int>::max();
    for (const QString& c : candidates) {
        const int d = editDistance(name, c);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    const int allowed = std::max<int>(2, static_cast<int>(name.size()) / 3);
    if (best.isEmpty() || bestDistance > allowed || best == name)
        return {};
    return best;
}

QString didYouMean(const QString& name, const QStringList& candidates)
{
    const QString n = nearestName(name, candidates);
    return n.isEmpty() ? QString() : QStringLiteral(" (did you mean '%1'?)").arg(n);
}

} // namespace bebal
