// "Steps do not allocate", with malloc counted (issue 12, item 5): after a warm-up, the steps
// of real example trials (controller, sensors, grasps, physics, and in an evaluation the ABORT
// expression after every step) make no heap allocation, counted by the malloc interposer in
// mallocmeter.cpp, which sees Qt, Box2D and libstdc++ allocations too. The one exception,
// counted apart and printed: Box2D's b2BlockAllocator takes a 16 KB chunk when a new contact
// needs more room than any before in that world (a few per trial; docs/reliability.md).
// tst_world's stepsDoNotAllocate counts operator new only, on a synthetic scene.

#include "mallocmeter.h"

#include "core/control/registry.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/trial.h"
#include "core/sim/world.h"

#include <QTest>

#include <box2d/box2d.h>

#include <memory>
#include <vector>

using namespace bebal;
namespace meter = bebal::reliability::mallocmeter;

namespace {

constexpr int kWarmUp = 300;
constexpr int kCounted = 800;

std::shared_ptr<TrialEvaluator> evaluatorFor(const QString& exp, LoadedExperiment* out = nullptr)
{
    auto loaded = loadExperiment(QStringLiteral(BEBAL_SOURCE_DIR "/") + exp, Registry::createDefault());
    if (!loaded) {
        qWarning("%s", qPrintable(loaded.error().front().toString()));
        return nullptr;
    }
    auto evaluator = TrialEvaluator::create(*loaded);
    if (!evaluator)
        return nullptr;
    if (out)
        *out = *loaded;
    return *evaluator;
}

/// Genes a quarter of the way into each range: not the shipped .var, still a working robot.
std::vector<double> genesOf(const LoadedExperiment& e)
{
    std::vector<double> genes;
    for (const GeneRange& r : e.settings.geneRanges)
        genes.push_back(r.min + 0.25 * (r.max - r.min));
    return genes;
}

/// Fails with the first allocations' call stacks when `count` is not 0; reports Box2D's
/// block-allocator chunks (counted apart, see mallocmeter.h and docs/reliability.md).
void expectNone(long count, const char* what)
{
    qInfo("%s: %ld allocation(s), and %ld of Box2D's 16 KB block-allocator chunks", what, count, meter::box2dChunks());
    if (count != 0) {
        std::fprintf(stderr, "%s: %ld allocation(s); the first:\n", what, count);
        meter::printBacktraces(stderr);
    }
    QCOMPARE(count, 0L);
}

} // namespace

class TestStepMallocs : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        if (!meter::available())
            QSKIP("the malloc counter is compiled out under sanitizers, which interpose malloc themselves");
    }

    void counterSeesEveryLibrary()
    {
        // The counter must see allocations made inside shared libraries, or 0 proves nothing.
        meter::start();
        QString text(5000, u'x'); // QArrayData::allocate, in libQt6Core
        const long qt = meter::stop();
        meter::start();
        auto numbers = std::make_unique<std::vector<int>>(1000); // operator new, in libstdc++
        const long cxx = meter::stop();
        b2World world(b2Vec2(0, 0));
        b2BodyDef def;
        def.type = b2_dynamicBody;
        meter::start();
        for (int i = 0; i < 200; ++i) // b2BlockAllocator's chunks come from b2Alloc, in libbox2d
            world.CreateBody(&def);
        const long box2dOther = meter::stop();
        const long box2d = meter::box2dChunks();
        // Through volatile pointers, so that the compiler cannot fold or drop the calls.
        void* (*volatile m)(std::size_t) = &std::malloc;
        void* (*volatile re)(void*, std::size_t) = &std::realloc;
        void* (*volatile ca)(std::size_t, std::size_t) = &std::calloc;
        meter::start();
        void* p = m(10);
        void* q = re(p, 20000);
        void* r = ca(3, 7);
        const long c = meter::stop();
        std::free(q);
        std::free(r);
        QVERIFY(text.size() == 5000 && numbers->size() == 1000);
        QVERIFY2(qt >= 1, "Qt's allocations are not counted");
        QVERIFY2(cxx >= 1, "operator new is not counted");
        QVERIFY2(box2d >= 1, "Box2D's block allocator's chunks are not counted");
        QCOMPARE(box2dOther, 0L);
        QCOMPARE(c, 3L);
    }

    void trialStepsDoNotMalloc_data()
    {
        QTest::addColumn<QString>("exp");
        QTest::newRow("construction-4") << u"examples/construction/construction-4.exp"_qs;
        QTest::newRow("construction-1") << u"examples/construction/construction-1.exp"_qs;
        QTest::newRow("gripper") << u"examples/gripper/gripper.exp"_qs;
        QTest::newRow("construction-stage-4") << u"examples/construction/construction-stage-4.exp"_qs; // sonar cones, Stage blobfinder, noise
    }

    void trialStepsDoNotMalloc()
    {
        QFETCH(QString, exp);
        LoadedExperiment e;
        auto evaluator = evaluatorFor(exp, &e);
        QVERIFY(evaluator);
        const std::vector<double> genes = genesOf(e);
        Trial trial(e.run.setup, evaluator->variablesFor(genes), 7);
        for (int i = 0; i < kWarmUp; ++i)
            QVERIFY(trial.step());
        const double before = trial.world().time();
        int steps = 0;
        meter::start();
        while (steps < kCounted && trial.step())
            ++steps;
        const long count = meter::stop();
        QCOMPARE(steps, kCounted);
        QVERIFY(trial.world().time() > before + 0.9 * kCounted * e.run.setup->interval);
        expectNone(count, qPrintable(exp));
    }

    void evaluationStepsDoNotMalloc()
    {
        // As the GA runs a trial: TrialEvaluator::evaluate, with the ABORT expression checked
        // after every step. Counted from the end of one step's afterStep to the start of the next.
        LoadedExperiment e;
        auto evaluator = evaluatorFor(u"examples/construction/construction-4.exp"_qs, &e);
        QVERIFY(evaluator);
        int step = 0;
        int counted = 0;
        meter::start();
        meter::stop();
        const Evaluation result = evaluator->evaluate(genesOf(e), 11, nullptr, [&](const Trial&) {
            if (step >= kWarmUp && step < kWarmUp + kCounted) {
                meter::stop();
                ++counted;
            }
            ++step;
            if (step >= kWarmUp && step < kWarmUp + kCounted)
                meter::resume();
        });
        const long count = meter::stop();
        QVERIFY(!result.failed);
        QCOMPARE(counted, kCounted);
        expectNone(count, "construction-4 evaluation");
    }
};

QTEST_GUILESS_MAIN(TestStepMallocs)
#include "tst_stepmallocs.moc"
