#include "core/formats/experimentfile.h"
#include "core/formats/varfile.h"
#include "widgets/variabletable.h"
#include "widgets/variabletablemodel.h"

#include <QAbstractItemModelTester>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace bebal;

namespace {

QString gripperPath(const char* file)
{
    return QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/") + QLatin1String(file);
}

/// The line of `text` that starts with `key`, whitespace collapsed.
QString lineOf(const QString& text, const QString& key)
{
    for (const QString& line : text.split(u'\n')) {
        if (line.startsWith(key + u' '))
            return line.simplified();
    }
    return {};
}

} // namespace

class TestVariableTableModel : public QObject {
    Q_OBJECT

private:
    static void loadGripper(VariableTableModel& model, bool withExperiment = true)
    {
        auto vars = VarFile::load(gripperPath("gripper.var"));
        QVERIFY(vars.has_value());
        std::optional<ExperimentFile> exp;
        if (withExperiment) {
            auto loaded = ExperimentFile::load(gripperPath("gripper.exp"));
            QVERIFY(loaded.has_value());
            exp = *loaded;
        }
        model.setFiles(*vars, exp);
    }

    static int row(const VariableTableModel& model, const char* name) { return model.rowOf(QLatin1String(name)); }

private Q_SLOTS:
    void columnsAndRoles()
    {
        QUndoStack stack;
        VariableTableModel model(&stack);
        loadGripper(model);
        QCOMPARE(model.rowCount(), 5);
        QCOMPARE(model.columnCount(), 5);
        QCOMPARE(model.headerData(VariableTableModel::GeneColumn, Qt::Horizontal).toString(), u"Gene"_qs);
        const int coef = row(model, "VAR_APPROACH_BLOCK_SPEED_COEF");
        QCOMPARE(coef, 0);
        QCOMPARE(model.index(coef, VariableTableModel::ValueColumn).data().toString(), u"3000"_qs);
        QCOMPARE(model.index(coef, VariableTableModel::GeneColumn).data(Qt::CheckStateRole).toInt(), int(Qt::Checked));
        QCOMPARE(model.index(coef, VariableTableModel::MinColumn).data().toString(), u"10"_qs);
        QCOMPARE(model.index(coef, VariableTableModel::MaxColumn).data().toString(), u"10000"_qs);
        const int angle = row(model, "VAR_AVOID_ANGLE");
        QCOMPARE(model.index(angle, VariableTableModel::GeneColumn).data(Qt::CheckStateRole).toInt(), int(Qt::Unchecked));
        QVERIFY(!model.index(angle, VariableTableModel::MinColumn).data().isValid());
        QVERIFY(!(model.flags(model.index(angle, VariableTableModel::MinColumn)) & Qt::ItemIsEditable));
        QVERIFY(model.flags(model.index(angle, VariableTableModel::GeneColumn)) & Qt::ItemIsUserCheckable);
        QVERIFY(!(model.flags(model.index(angle, VariableTableModel::NameColumn)) & Qt::ItemIsEditable));
        QVERIFY(!model.isModified());
    }

    void passesModelTesterThroughEdits()
    {
        QUndoStack stack;
        VariableTableModel model(&stack);
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        loadGripper(model);
        const int angle = row(model, "VAR_AVOID_ANGLE");
        QVERIFY(model.setData(model.index(angle, VariableTableModel::ValueColumn), u"35"_qs));
        QVERIFY(model.setData(model.index(angle, VariableTableModel::GeneColumn), Qt::Checked, Qt::CheckStateRole));
        QVERIFY(model.setData(model.index(angle, VariableTableModel::MinColumn), u"-10"_qs));
        QVERIFY(model.setData(model.index(angle, VariableTableModel::MaxColumn), u"50"_qs));
        QVERIFY(model.setData(model.index(0, VariableTableModel::GeneColumn), Qt::Unchecked, Qt::CheckStateRole));
        QCOMPARE(stack.count(), 5);
        while (stack.canUndo())
            stack.undo();
        QVERIFY(!model.isModified());
        while (stack.canRedo())
            stack.redo();
        QVERIFY(model.isModified());
        loadGripper(model, false);
        QCOMPARE(model.rowCount(), 5);
    }

    void valueEditEmitsVariableEdited()
    {
        QUndoStack stack;
        VariableTableModel model(&stack);
        loadGripper(model);
        QSignalSpy edited(&model, &VariableTableModel::variableEdited);
        QSignalSpy modified(&model, &VariableTableModel::modifiedChanged);
        const QModelIndex sonar = model.index(row(model, "VAR_AVOID_SONAR_MIN"), VariableTableModel::ValueColumn);
        QVERIFY(model.setData(sonar, u" 0.75 "_qs));
        QCOMPARE(edited.size(), 1);
        QCOMPARE(edited.at(0).at(0).toString(), u"VAR_AVOID_SONAR_MIN"_qs);
        QCOMPARE(edited.at(0).at(1).toDouble(), 0.75);
        QCOMPARE(model.varFile().value(u"VAR_AVOID_SONAR_MIN"_qs), 0.75);
        QCOMPARE(sonar.data().toString(), u"0.75"_qs);
        QCOMPARE(modified.size(), 1);
        QVERIFY(model.isModified());
        // Comments and other lines survive; only the edited line is rewritten.
        const QString text = model.varFile().toText();
        QVERIFY2(text.contains(u"\nVAR_AVOID_SONAR_MIN 0.75\n"_qs), qPrintable(text));
        QVERIFY(text.contains(u"# the gene: speed (m/s)"_qs));
        QVERIFY(text.startsWith(u"# Variables of the gripper experiment.\n"_qs));
        // Hex is a number too.
        QVERIFY(model.setData(sonar, u"0x10"_qs));
        QCOMPARE(edited.at(1).at(1).toDouble(), 16.0);
        // The same value again is no edit.
        QVERIFY(model.setData(sonar, u"16"_qs));
        QCOMPARE(stack.count(), 2);
        // Undo tells the simulation too.
        stack.undo();
        stack.undo();
        QCOMPARE(edited.size(), 4);
        QCOMPARE(edited.at(3).at(1).toDouble(), 0.6);
        QVERIFY(!model.isModified());
        QCOMPARE(stack.undoText(), QString());
        stack.redo();
        QCOMPARE(stack.undoText(), u"Set VAR_AVOID_SONAR_MIN to 0.75"_qs);
        model.markSaved();
        QVERIFY(!model.isModified());
    }

    void badTextIsRejectedNeverStored()
    {
        QUndoStack stack;
        VariableTableModel model(&stack);
        loadGripper(model);
        QSignalSpy rejected(&model, &VariableTableModel::editRejected);
        QSignalSpy edited(&model, &VariableTableModel::variableEdited);
        const QModelIndex sonar = model.index(row(model, "VAR_AVOID_SONAR_MIN"), VariableTableModel::ValueColumn);
        QVERIFY(!model.setData(sonar, u"abc"_qs));
        QCOMPARE(rejected.at(0).at(0).toString(), u"the value of 'VAR_AVOID_SONAR_MIN' must be a number, not 'abc'"_qs);
        QVERIFY(!model.setData(sonar, u"1,5"_qs));
        QCOMPARE(rejected.at(1).at(0).toString(), u"the value of 'VAR_AVOID_SONAR_MIN' must be a number, not '1,5'"_qs);
        QVERIFY(!model.setData(sonar, u"1e999"_qs));
        QCOMPARE(rejected.at(2).at(0).toString(), u"the value of 'VAR_AVOID_SONAR_MIN' must be a finite number, not '1e999'"_qs);
        QVERIFY(!model.setData(sonar, u"nan"_qs));
        QVERIFY(!model.setData(sonar, u""_qs));
        QCOMPARE(rejected.at(4).at(0).toString(), u"the value of 'VAR_AVOID_SONAR_MIN' must be a number, not ''"_qs);
        // A gene's value stays inside its range; its range keeps containing the value.
        const int coef = row(model, "VAR_APPROACH_BLOCK_SPEED_COEF");
        QVERIFY(!model.setData(model.index(coef, VariableTableModel::ValueColumn), u"20000"_qs));
        QCOMPARE(rejected.at(5).at(0).toString(),
                 u"the value 20000 of 'VAR_APPROACH_BLOCK_SPEED_COEF' is outside its gene range [10, 10000]; widen the range first"_qs);
        QVERIFY(!model.setData(model.index(coef, VariableTableModel::MinColumn), u"5000"_qs));
        QCOMPARE(rejected.at(6).at(0).toString(),
                 u"the min 5000 of 'VAR_APPROACH_BLOCK_SPEED_COEF' is above its value 3000; a gene's range must contain its value"_qs);
        QVERIFY(!model.setData(model.index(coef, VariableTableModel::MaxColumn), u"100"_qs));
        QCOMPARE(rejected.at(7).at(0).toString(),
                 u"the max 100 of 'VAR_APPROACH_BLOCK_SPEED_COEF' is below its value 3000; a gene's range must contain its value"_qs);
        QVERIFY(!model.setData(model.index(coef, VariableTableModel::MaxColumn), u"x"_qs));
        QCOMPARE(rejected.at(8).at(0).toString(), u"the max of 'VAR_APPROACH_BLOCK_SPEED_COEF' must be a number, not 'x'"_qs);
        // A range on a non-gene.
        QVERIFY(!model.editBound(u"VAR_AVOID_SPEED"_qs, VariableTableModel::MinColumn, u"0"_qs));
        QCOMPARE(rejected.at(9).at(0).toString(), u"make 'VAR_AVOID_SPEED' a gene before setting its range"_qs);

        QCOMPARE(stack.count(), 0);
        QCOMPARE(edited.size(), 0);
        QCOMPARE(model.varFile().value(u"VAR_AVOID_SONAR_MIN"_qs), 0.6);
        QCOMPARE(model.geneSettings().range(u"VAR_APPROACH_BLOCK_SPEED_COEF"_qs), (GeneRange{10, 10000}));
        QVERIFY(!model.isModified());
    }

    void genesWriteTheExperiment()
    {
        QUndoStack stack;
        VariableTableModel model(&stack);
        loadGripper(model);
        const QString original = model.experiment().toText();
        QCOMPARE(lineOf(original, u"GENES"_qs), u"GENES VAR_APPROACH_BLOCK_SPEED_COEF"_qs);

        // Switching on a gene: a range around its value, appended to the chromosome.
        const int angle = row(model, "VAR_AVOID_ANGLE");
        QVERIFY(model.setData(model.index(angle, VariableTableModel::GeneColumn), Qt::Checked, Qt::CheckStateRole));
        QCOMPARE(model.index(angle, VariableTableModel::MinColumn).data().toString(), u"0"_qs);
        QCOMPARE(model.index(angle, VariableTableModel::MaxColumn).data().toString(), u"80"_qs);
        QVERIFY(model.setData(model.index(angle, VariableTableModel::MinColumn), u"-20.5"_qs));
        QVERIFY(model.setData(model.index(angle, VariableTableModel::MaxColumn), u"90"_qs));
        QString text = model.experiment().toText();
        QCOMPARE(lineOf(text, u"GENES"_qs), u"GENES VAR_APPROACH_BLOCK_SPEED_COEF:VAR_AVOID_ANGLE"_qs);
        QCOMPARE(lineOf(text, u"GENE_RANGES"_qs), u"GENE_RANGES 10-10000:-20.5-90"_qs);
        // Everything else of the file is kept.
        QVERIFY(text.startsWith(u"# The thesis's gripper experiment file"_qs));
        QCOMPARE(text.count(u'\n'), original.count(u'\n'));
        QCOMPARE(model.experiment().genes, (QStringList{u"VAR_APPROACH_BLOCK_SPEED_COEF"_qs, u"VAR_AVOID_ANGLE"_qs}));

        // Switching the old gene off.
        QVERIFY(model.setData(model.index(0, VariableTableModel::GeneColumn), Qt::Unchecked, Qt::CheckStateRole));
        text = model.experiment().toText();
        QCOMPARE(lineOf(text, u"GENES"_qs), u"GENES VAR_AVOID_ANGLE"_qs);
        QCOMPARE(lineOf(text, u"GENE_RANGES"_qs), u"GENE_RANGES -20.5-90"_qs);
        // The experiment it writes parses back, and its genes are variables.
        const auto reread = ExperimentFile::parse(text, u"gripper.exp"_qs);
        QVERIFY(reread.has_value());
        QCOMPARE(reread->genes, QStringList{u"VAR_AVOID_ANGLE"_qs});
        QCOMPARE(reread->geneRanges, (QList<GeneRange>{{-20.5, 90}}));
        QVERIFY(reread->checkGenes(model.varFile()).isEmpty());

        // Undo puts the old gene back where it was in the chromosome, with its range.
        stack.undo();
        QCOMPARE(lineOf(model.experiment().toText(), u"GENES"_qs), u"GENES VAR_APPROACH_BLOCK_SPEED_COEF:VAR_AVOID_ANGLE"_qs);
        // Switching off and on again restores the last range.
        QVERIFY(model.editGene(u"VAR_AVOID_ANGLE"_qs, false));
        QVERIFY(model.editGene(u"VAR_AVOID_ANGLE"_qs, true));
        QCOMPARE(model.geneSettings().range(u"VAR_AVOID_ANGLE"_qs), (GeneRange{-20.5, 90}));
        while (stack.canUndo())
            stack.undo();
        QCOMPARE(model.experiment().toText(), original);
        QVERIFY(!model.isModified());

        QTemporaryDir dir;
        const QString path = dir.filePath(u"out.exp"_qs);
        QVERIFY(model.setData(model.index(angle, VariableTableModel::GeneColumn), Qt::Checked, Qt::CheckStateRole));
        QVERIFY(!model.experiment().save(path).has_value());
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(lineOf(QString::fromUtf8(f.readAll()), u"GENE_RANGES"_qs), u"GENE_RANGES 10-10000:0-80"_qs);
    }

    void genesNeedAnExperiment()
    {
        QUndoStack stack;
        VariableTableModel model(&stack);
        loadGripper(model, false);
        QSignalSpy rejected(&model, &VariableTableModel::editRejected);
        const QModelIndex gene = model.index(1, VariableTableModel::GeneColumn);
        QVERIFY(!(model.flags(gene) & Qt::ItemIsUserCheckable));
        QVERIFY(!gene.data(Qt::CheckStateRole).isValid());
        QVERIFY(!model.setData(gene, Qt::Checked, Qt::CheckStateRole));
        QCOMPARE(rejected.at(0).at(0).toString(), u"open an experiment (.exp) to make 'VAR_AVOID_SONAR_MIN' a gene"_qs);
        QVERIFY(!model.hasExperiment());
    }

    void tableFiltersSortsAndShowsRefusals()
    {
        QUndoStack stack;
        VariableTableModel model(&stack);
        loadGripper(model);
        VariableTable table(&model);
        QSortFilterProxyModel* proxy = table.proxy();
        QCOMPARE(proxy->rowCount(), 5);
        // File order until sorted.
        QCOMPARE(proxy->index(0, 0).data().toString(), u"VAR_APPROACH_BLOCK_SPEED_COEF"_qs);
        QCOMPARE(proxy->index(4, 0).data().toString(), u"VAR_WANDER_SPEED"_qs);
        table.filterEdit()->setText(u"avoid"_qs);
        QCOMPARE(proxy->rowCount(), 3);
        table.view()->sortByColumn(VariableTableModel::ValueColumn, Qt::DescendingOrder);
        QCOMPARE(proxy->index(0, 0).data().toString(), u"VAR_AVOID_ANGLE"_qs);
        QCOMPARE(proxy->index(1, 0).data().toString(), u"VAR_AVOID_SONAR_MIN"_qs);
        QCOMPARE(proxy->index(2, 0).data().toString(), u"VAR_AVOID_SPEED"_qs);
        // Numeric, not text, order: 100 sorts above 40.
        QVERIFY(proxy->setData(proxy->index(2, VariableTableModel::ValueColumn), u"100"_qs));
        QCOMPARE(proxy->index(0, 0).data().toString(), u"VAR_AVOID_SPEED"_qs);
        QCOMPARE(model.varFile().value(u"VAR_AVOID_SPEED"_qs), 100.0);

        QVERIFY(!proxy->setData(proxy->index(0, VariableTableModel::ValueColumn), u"fast"_qs));
        QCOMPARE(table.messageLabel()->text(), u"the value of 'VAR_AVOID_SPEED' must be a number, not 'fast'"_qs);
        QVERIFY(proxy->setData(proxy->index(0, VariableTableModel::ValueColumn), u"0.2"_qs));
        QVERIFY(table.messageLabel()->text().isEmpty());
        table.filterEdit()->clear();
        QCOMPARE(proxy->rowCount(), 5);
    }
};

QTEST_MAIN(TestVariableTableModel)
#include "tst_variabletablemodel.moc"
