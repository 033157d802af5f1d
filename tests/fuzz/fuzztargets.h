#pragma once

#include <QByteArrayView>

// One function per fuzz target, defined in tests/fuzz/fuzz_<target>.cpp: feeds one input to
// the loader's real entry points. Returns normally whatever the input; a crash, a sanitizer
// report or a broken invariant (bebal::fuzz::require) aborts.
namespace bebal::fuzz {

/// behaviours: bytes → BehaviourDocument::load (a file: encoding detection) and ::parse, then
/// toXml() → parse must give the same document.
void feedBehaviours(QByteArrayView input);
/// varfile: VarFile::parse; an accepted file's toText() is the input unchanged.
void feedVarFile(QByteArrayView input);
/// experimentfile: ExperimentFile::parse, the queries, checkGenes(); toText() is the input unchanged.
void feedExperimentFile(QByteArrayView input);
/// worldfile: WorldFile::parse with includes served from the input's other files (splitFiles),
/// then SceneBuilder::build.
void feedWorldFile(QByteArrayView input);
/// playerconfig: PlayerConfig::parse and its queries.
void feedPlayerConfig(QByteArrayView input);
/// fitness: FitnessExpression::compile over the metrics and two variables, then evaluate(),
/// holds() and a clone's evaluate().
void feedFitness(QByteArrayView input);
/// checkpoint: Checkpoint::load of the input as checkpoint.json; an accepted checkpoint saves
/// and loads back equal.
void feedCheckpoint(QByteArrayView input);
/// runlog: a run folder (checkpoint.json, then results.csv / NNNN.gen / run.log / best.var as
/// further files) → Checkpoint::load, RunLog::reopen, as `bebal evolve --resume` does.
void feedRunLog(QByteArrayView input);
/// validator: a behaviours XML, then optionally a `.var` as a second file → Validator::check
/// and ::compile with Registry::createDefault(), with and without known zones.
void feedValidator(QByteArrayView input);

} // namespace bebal::fuzz
