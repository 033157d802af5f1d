// libFuzzer target "experimentfile": `.exp` files (core/formats/experimentfile).
#include "tests/fuzz/fuzzsupport.h"
#include "tests/fuzz/fuzztargets.h"

#include "core/formats/experimentfile.h"
#include "core/formats/varfile.h"

#include <limits>

namespace bebal::fuzz {

void feedExperimentFile(QByteArrayView input)
{
    const QString text = QString::fromUtf8(input);
    auto exp = ExperimentFile::parse(text, QStringLiteral("fuzz.exp"));
    if (!exp) {
        require(!exp.error().isEmpty(), "a rejected .exp has a diagnostic");
        return;
    }
    // SPEC §4: the file keeps its original lines; nothing was changed.
    require(exp->toText() == text, "ExperimentFile::toText() of an unchanged file is its text");
    for (const QString& key : ExperimentFile::knownKeys()) {
        if (exp->isSet(key))
            require(exp->lineOf(key) >= 1 && exp->valueColumnOf(key) >= 1, "a written key has a position");
    }
    (void)exp->resolve(exp->world);
    (void)exp->resolve(exp->behavioursFile);
    static const VarFile vars = *VarFile::parse(QStringLiteral("VAR_A 1\nVAR_B 2\n"), QStringLiteral("fuzz.var"));
    (void)exp->checkGenes(vars);
    // A changed value is rewritten in place and reads back. A larger population keeps every
    // constraint that involves it (NUM_ELITE < POPULATION_SIZE, TOURNAMENT_SIZE <= it) true.
    if (exp->populationSize == std::numeric_limits<int>::max())
        return;
    ExperimentFile changed = *exp;
    changed.populationSize = exp->populationSize + 1;
    auto again = ExperimentFile::parse(changed.toText(), QStringLiteral("fuzz.exp"));
    require(again.has_value() && again->populationSize == changed.populationSize, "a changed .exp reads back");
}

} // namespace bebal::fuzz

BEBAL_FUZZ_TARGET(bebal::fuzz::feedExperimentFile)
