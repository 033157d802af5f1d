#pragma once

// Reading and comparing run folders for the kill checks (check_kill_resume, tst_killsave):
// what a finished run must share with an uninterrupted one, and a run.log reader that
// survives a torn last line.

#include "core/evolve/checkpoint.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QStringList>

#include <map>
#include <vector>

namespace bebal::reliability {

inline QByteArray readBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// The lines of a CSV file with column `drop` blanked (-1: none): the wall-time columns
/// (results.csv's `time`, NNNN.gen's `time_ms`) differ between runs, nothing else may.
inline QStringList csvWithoutColumn(const QString& path, int drop)
{
    QStringList out;
    for (const QString& line : QString::fromUtf8(readBytes(path)).split(u'\n')) {
        QStringList cells = line.split(u',');
        if (drop >= 0 && drop < cells.size())
            cells[drop].clear();
        out << cells.join(u',');
    }
    return out;
}

/// Leftovers of an interrupted QSaveFile (NAME.XXXXXX next to NAME): harmless, but counted.
inline QStringList saveLeftovers(const QString& runDir)
{
    static const QRegularExpression re(QStringLiteral("^(checkpoint\\.json|results\\.csv|best\\.var|\\d{4,9}\\.gen)\\.[A-Za-z0-9]{6}$"));
    QStringList out;
    for (const QString& name : QDir(runDir).entryList(QDir::Files))
        if (re.match(name).hasMatch())
            out << name;
    return out;
}

/// What differs between two finished run folders, apart from wall times and run.log; empty
/// when they are identical. Compares the NNNN.gen files, results.csv, best.var and checkpoint.json.
inline QStringList compareRunFolders(const QString& got, const QString& want)
{
    QStringList problems;
    const QStringList gens = QDir(want).entryList({QStringLiteral("*.gen")}, QDir::Files, QDir::Name);
    const QStringList gotGens = QDir(got).entryList({QStringLiteral("*.gen")}, QDir::Files, QDir::Name);
    if (gens != gotGens)
        problems << QStringLiteral("generation files differ: %1 instead of %2").arg(gotGens.join(u' '), gens.join(u' '));
    for (const QString& name : gens) {
        if (gotGens.contains(name) && csvWithoutColumn(got + u'/' + name, 1) != csvWithoutColumn(want + u'/' + name, 1))
            problems << QStringLiteral("%1 differs").arg(name);
    }
    if (csvWithoutColumn(got + u"/results.csv"_qs, 4) != csvWithoutColumn(want + u"/results.csv"_qs, 4))
        problems << QStringLiteral("results.csv differs");
    if (readBytes(got + u"/best.var"_qs) != readBytes(want + u"/best.var"_qs) || readBytes(want + u"/best.var"_qs).isEmpty())
        problems << QStringLiteral("best.var differs");
    auto a = Checkpoint::load(got);
    auto b = Checkpoint::load(want);
    if (!a || !b) {
        problems << QStringLiteral("checkpoint: %1").arg(!a ? a.error() : b.error());
    } else {
        for (auto* c : {&*a, &*b}) {
            for (GenerationStats& s : c->history)
                s.timeSeconds = 0;
            c->experiment.clear(); // the folders' own paths
            c->settings.clear();   // the run's identity, not its result (the studio fingerprints its documents)
        }
        if (!(*a == *b))
            problems << QStringLiteral("checkpoint.json differs");
    }
    return problems;
}

/// run.log as a sequence of sessions (a "new run" or "resumed from the checkpoint of
/// generation G" line starts one). Lines are "TIMESTAMP message"; a line cut by a kill
/// (no newline, the next session's first line glued to it) is split at the next timestamp
/// and counted as torn, never taken for a message.
struct RunLogSessions {
    struct Session {
        int resumedFrom = -1;      ///< the checkpoint it resumed from, -1 for the new run
        std::vector<int> completed; ///< "generation K: min …" lines, in order
        bool evaluating = false;   ///< it logged "evaluating generation …"
        bool finished = false;     ///< "finished after …" or "target fitness … reached"
    };
    std::vector<Session> sessions;
    int tornLines = 0;
    int lines = 0;

    static RunLogSessions read(const QString& path)
    {
        static const QRegularExpression stamp(QStringLiteral("\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\d\\.\\d{3} "));
        static const QRegularExpression resumed(QStringLiteral("^resumed from the checkpoint of generation (\\d+)$"));
        static const QRegularExpression completed(QStringLiteral("^generation (\\d+): min "));
        RunLogSessions out;
        const QString text = QString::fromUtf8(readBytes(path));
        QStringList messages;
        for (const QString& raw : text.split(u'\n', Qt::SkipEmptyParts)) {
            // Every timestamp in the line starts a message; text before the first is a torn tail.
            qsizetype at = 0;
            auto it = stamp.globalMatch(raw);
            std::vector<qsizetype> starts;
            while (it.hasNext())
                starts.push_back(it.next().capturedStart());
            if (starts.empty() || starts.front() != 0)
                ++out.tornLines;
            for (std::size_t i = 0; i < starts.size(); ++i) {
                at = starts[i];
                const qsizetype end = i + 1 < starts.size() ? starts[i + 1] : raw.size();
                if (i + 1 < starts.size())
                    ++out.tornLines; // a message cut short by the next session's first line
                messages << raw.mid(at + 24, end - at - 24);
            }
        }
        for (const QString& m : messages) {
            ++out.lines;
            if (m.startsWith(u"new run"_qs)) {
                out.sessions.push_back({});
            } else if (const auto r = resumed.match(m); r.hasMatch()) {
                out.sessions.push_back({});
                out.sessions.back().resumedFrom = r.captured(1).toInt();
            } else if (out.sessions.empty()) {
                continue;
            } else if (const auto c = completed.match(m); c.hasMatch()) {
                out.sessions.back().completed.push_back(c.captured(1).toInt());
            } else if (m.startsWith(u"evaluating generation"_qs)) {
                out.sessions.back().evaluating = true;
            } else if (m.startsWith(u"finished after"_qs) || (m.startsWith(u"target fitness"_qs) && m.contains(u"reached"_qs))) {
                out.sessions.back().finished = true;
            }
        }
        return out;
    }
};

} // namespace bebal::reliability
