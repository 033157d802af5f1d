// check_kill_resume: SIGKILLs a real evolution at random moments, resumes it until it finishes,
// and checks that it ends exactly as an uninterrupted run and that at most the generation in
// flight at each kill was redone (issue 12, item 4).
//
//   check_kill_resume --source DIR (--bebal BEBAL | --studio STUDIO_CHILD) [--example examples/gripper/gripper.exp]
//                     [--generations N] [--runs R] [--seed S] [--work DIR] [--threads T] [--keep]
//
// The reference is `bebal evolve -e EXP` uninterrupted (with --studio too: the studio's resumed
// run must match the CLI's). Then R times: a fresh copy of the example, started (`bebal evolve
// -e`, or the studio child's "start"), killed 1-3 times, each time by one of three seeded plans,
//   time        after a random delay within the run's expected remaining time,
//   checkpoint  at the k-th creation of checkpoint.json (or its QSaveFile temporary) in the run
//               folder, seen through inotify: the writer is inside its save,
//   file        at the k-th file-system event of any kind in the run folder (a .gen, results.csv,
//               best.var or run.log being written),
// and resumed (`bebal evolve --resume`, the studio child's "resume") after each kill (started
// again if no checkpoint was written yet). Exit 0 if every run matched, 1 if not, 2 on bad usage.

#include "runfolder.h"

#include "core/formats/experimentfile.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QRandomGenerator>
#include <QTemporaryDir>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <csignal>
#include <fcntl.h>
#include <poll.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace bebal;
using namespace bebal::reliability;

namespace {

enum class Plan { None, Time, Checkpoint, File };

const char* planName(Plan p)
{
    switch (p) {
    case Plan::Time: return "time";
    case Plan::Checkpoint: return "checkpoint";
    case Plan::File: return "file";
    case Plan::None: break;
    }
    return "none";
}

struct Options {
    QString source, bebal, studio, example = u"examples/gripper/gripper.exp"_qs, work;
    int generations = 40, runs = 20, threads = 1;
    quint64 seed = 12;
    bool keep = false;
};

bool copyTree(const QString& from, const QString& to)
{
    QDir().mkpath(to);
    const QDir dir(from);
    for (const QFileInfo& f : dir.entryInfoList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot)) {
        const QString target = to + u'/' + f.fileName();
        if (f.isDir() ? !copyTree(f.filePath(), target) : !QFile::copy(f.filePath(), target))
            return false;
    }
    return true;
}

/// Copies the example's folder into `root` in its layout (its world's includes are found by name
/// through the world search path), with GENERATIONS and THREADS set in the .exp; returns the .exp's path.
QString prepare(const Options& o, const QString& root)
{
    const QString exampleDir = QFileInfo(o.example).path();
    if (!copyTree(o.source + u'/' + exampleDir, root + u'/' + exampleDir))
        return {};
    const QString exp = root + u'/' + o.example;
    QStringList lines = QString::fromUtf8(readBytes(exp)).split(u'\n');
    lines.removeIf([](const QString& l) { return l.startsWith(u"GENERATIONS"_qs) || l.startsWith(u"THREADS"_qs); });
    lines << QStringLiteral("GENERATIONS %1").arg(o.generations) << QStringLiteral("THREADS %1").arg(o.threads) << QString();
    QFile f(exp);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(lines.join(u'\n').toUtf8()) < 0)
        return {};
    return exp;
}

QString logFolderOf(const QString& exp)
{
    auto e = ExperimentFile::load(exp);
    if (!e)
        return {};
    return e->resolve(e->logFolder.isEmpty() ? u"log"_qs : e->logFolder);
}

/// The newest run_NNNN folder in `logFolder`, empty if none.
QString newestRun(const QString& logFolder)
{
    const QStringList runs = QDir(logFolder).entryList({u"run_*"_qs}, QDir::Dirs, QDir::Name);
    return runs.isEmpty() ? QString() : logFolder + u'/' + runs.back();
}

/// Starts `argv` with stdout and stderr appended to `logPath`; the child's pid.
pid_t launch(const QStringList& argv, const QString& logPath, bool offscreen)
{
    std::vector<QByteArray> bytes;
    for (const QString& a : argv)
        bytes.push_back(QFile::encodeName(a));
    std::vector<char*> args;
    for (QByteArray& b : bytes)
        args.push_back(b.data());
    args.push_back(nullptr);
    const QByteArray log = QFile::encodeName(logPath);
    const pid_t pid = fork();
    if (pid == 0) {
        const int fd = ::open(log.constData(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
            close(fd);
        }
        if (offscreen)
            setenv("QT_QPA_PLATFORM", "offscreen", 1);
        execv(args[0], args.data());
        _exit(127);
    }
    return pid;
}

struct Outcome {
    bool killed = false;
    int status = 0; ///< waitpid status when not killed
};

/// Watches `runDir` (or, for a new run, `logFolder` until the run folder appears) and kills
/// `pid` per `plan`: after `delayMs`, or at the `count`-th matching inotify event.
Outcome supervise(pid_t pid, Plan plan, qint64 delayMs, int count, const QString& logFolder, const QString& runDir)
{
    const int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    constexpr uint32_t kMask = IN_CREATE | IN_MOVED_TO | IN_MODIFY | IN_CLOSE_WRITE;
    int runWatch = -1;
    int logWatch = -1;
    if (plan == Plan::Checkpoint || plan == Plan::File) {
        if (!runDir.isEmpty())
            runWatch = inotify_add_watch(fd, QFile::encodeName(runDir).constData(), kMask);
        else
            logWatch = inotify_add_watch(fd, QFile::encodeName(logFolder).constData(), IN_CREATE);
    }
    QElapsedTimer clock;
    clock.start();
    int seen = 0;
    Outcome out;
    alignas(inotify_event) char buffer[8192];
    for (;;) {
        int status = 0;
        if (waitpid(pid, &status, WNOHANG) == pid) {
            out.status = status;
            break;
        }
        bool fire = plan == Plan::Time && clock.elapsed() >= delayMs;
        if (fd >= 0 && !fire) {
            pollfd p{fd, POLLIN, 0};
            const int timeout = plan == Plan::Time ? int(std::clamp<qint64>(delayMs - clock.elapsed(), 0, 5)) : 5;
            if (poll(&p, 1, timeout) > 0) {
                const ssize_t n = read(fd, buffer, sizeof buffer);
                for (ssize_t at = 0; at < n && !fire;) {
                    const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
                    at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
                    const QString name = e->len ? QFile::decodeName(e->name) : QString();
                    if (e->wd == logWatch && (e->mask & IN_ISDIR) && name.startsWith(u"run_"_qs)) {
                        runWatch = inotify_add_watch(fd, QFile::encodeName(logFolder + u'/' + name).constData(), kMask);
                    } else if (e->wd == runWatch) {
                        const bool counts = plan == Plan::File ||
                                            (name.startsWith(u"checkpoint.json"_qs) && (e->mask & IN_CREATE));
                        if (counts && ++seen >= count)
                            fire = true;
                    }
                }
            }
        } else if (!fire) {
            usleep(2000);
        }
        if (fire) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            out.killed = true;
            break;
        }
    }
    if (fd >= 0)
        close(fd);
    return out;
}

QStringList startCommand(const Options& o, const QString& exp)
{
    if (!o.studio.isEmpty())
        return {o.studio, u"start"_qs, exp};
    return {o.bebal, u"evolve"_qs, u"-e"_qs, exp};
}

QStringList resumeCommand(const Options& o, const QString& exp, const QString& runDir)
{
    if (!o.studio.isEmpty())
        return {o.studio, u"resume"_qs, exp, runDir};
    return {o.bebal, u"evolve"_qs, u"--resume"_qs, runDir};
}

struct Totals {
    int runs = 0, identical = 0, kills = 0, resumes = 0, restarts = 0, redone = 0, leftovers = 0, torn = 0;
    std::map<Plan, int> byPlan;
};

std::optional<Options> parse(const QStringList& args)
{
    Options o;
    for (qsizetype i = 1; i < args.size(); ++i) {
        const QString& a = args[i];
        const QString v = i + 1 < args.size() ? args[i + 1] : QString();
        if (a == u"--keep"_qs) {
            o.keep = true;
            continue;
        }
        if (v.isEmpty())
            return std::nullopt;
        ++i;
        if (a == u"--source"_qs) o.source = v;
        else if (a == u"--bebal"_qs) o.bebal = v;
        else if (a == u"--studio"_qs) o.studio = v;
        else if (a == u"--example"_qs) o.example = v;
        else if (a == u"--work"_qs) o.work = v;
        else if (a == u"--generations"_qs) o.generations = v.toInt();
        else if (a == u"--runs"_qs) o.runs = v.toInt();
        else if (a == u"--threads"_qs) o.threads = v.toInt();
        else if (a == u"--seed"_qs) o.seed = v.toULongLong();
        else return std::nullopt;
    }
    if (o.source.isEmpty() || o.bebal.isEmpty() || o.generations < 2 || o.runs < 1 || o.threads < 1)
        return std::nullopt;
    return o;
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const auto parsed = parse(app.arguments());
    if (!parsed) {
        std::fprintf(stderr, "usage: check_kill_resume --source DIR --bebal BEBAL [--studio STUDIO_CHILD] [--example EXP] "
                             "[--generations N>=2] [--runs R] [--seed S] [--work DIR] [--threads T] [--keep]\n");
        return 2;
    }
    const Options o = *parsed;
    QTemporaryDir tmp(o.work.isEmpty() ? QDir::tempPath() + u"/killresume-XXXXXX"_qs : o.work + u"/killresume-XXXXXX"_qs);
    tmp.setAutoRemove(!o.keep);
    const QString root = tmp.path();
    const QString who = o.studio.isEmpty() ? u"bebal evolve"_qs : u"the studio"_qs;

    // The uninterrupted reference, always from the CLI.
    const QString refExp = prepare(o, root + u"/reference"_qs);
    if (refExp.isEmpty()) {
        std::fprintf(stderr, "cannot copy %s from %s\n", qPrintable(o.example), qPrintable(o.source));
        return 2;
    }
    QElapsedTimer clock;
    clock.start();
    const pid_t refPid = launch({o.bebal, u"evolve"_qs, u"-e"_qs, refExp}, root + u"/reference/session.log"_qs, false);
    const Outcome ref = supervise(refPid, Plan::None, 0, 0, {}, {});
    const qint64 refMs = clock.elapsed();
    const QString refRun = newestRun(logFolderOf(refExp));
    if (!WIFEXITED(ref.status) || WEXITSTATUS(ref.status) != 0 || refRun.isEmpty()) {
        std::fprintf(stderr, "the reference run failed:\n%s\n", readBytes(root + u"/reference/session.log"_qs).constData());
        return 1;
    }
    std::printf("reference: %s, %d generations, uninterrupted in %lld ms\n", qPrintable(o.example), o.generations,
                static_cast<long long>(refMs));

    QRandomGenerator rng(o.seed);
    Totals t;
    for (int r = 1; r <= o.runs; ++r) {
        const QString dir = root + QStringLiteral("/run%1").arg(r, 2, 10, QLatin1Char('0'));
        const QString exp = prepare(o, dir);
        const QString logFolder = logFolderOf(exp);
        QDir().mkpath(logFolder);
        const int plannedKills = 1 + static_cast<int>(rng.bounded(3));
        int kills = 0, sessions = 0;
        QString runDir;
        QStringList notes;
        bool finished = false, failed = false;
        while (!finished && !failed) {
            // Resume the newest run that has a checkpoint, else start again.
            const QString candidate = newestRun(logFolder);
            const bool resume = sessions > 0 && !candidate.isEmpty() && QFile::exists(candidate + u"/checkpoint.json"_qs);
            if (sessions > 0 && !resume)
                ++t.restarts;
            if (resume)
                ++t.resumes;
            runDir = resume ? candidate : QString();
            const auto checkpoint = resume ? Checkpoint::load(runDir) : std::expected<Checkpoint, QString>(std::unexpected(QString()));
            const int done = checkpoint ? checkpoint->generation : 0;
            const int left = o.generations - done;
            Plan plan = Plan::None;
            qint64 delay = 0;
            int count = 0;
            if (kills < plannedKills && left > 1) {
                plan = static_cast<Plan>(1 + rng.bounded(3));
                // The studio takes longer to start than bebal evolve (a MainWindow, the project).
                const qint64 span = refMs * left / o.generations + (o.studio.isEmpty() ? 0 : 1000);
                delay = static_cast<qint64>(rng.bounded(static_cast<quint32>(std::max<qint64>(1, span))));
                count = plan == Plan::Checkpoint ? 1 + static_cast<int>(rng.bounded(static_cast<quint32>(left - 1)))
                                                 : 1 + static_cast<int>(rng.bounded(static_cast<quint32>(10 * left)));
            }
            const QStringList command = resume ? resumeCommand(o, exp, runDir) : startCommand(o, exp);
            const QString sessionLog = dir + QStringLiteral("/session%1.log").arg(++sessions);
            const pid_t pid = launch(command, sessionLog, !o.studio.isEmpty());
            const Outcome out = supervise(pid, plan, delay, count, logFolder, runDir);
            if (out.killed) {
                ++kills;
                ++t.kills;
                ++t.byPlan[plan];
                const QString killedRun = newestRun(logFolder);
                auto cp = killedRun.isEmpty() ? std::expected<Checkpoint, QString>(std::unexpected(QString()))
                                              : Checkpoint::load(killedRun);
                notes << QStringLiteral("%1 kill -> checkpoint %2").arg(QLatin1StringView(planName(plan))).arg(cp ? cp->generation : 0);
            } else if (WIFEXITED(out.status) && WEXITSTATUS(out.status) == 0) {
                finished = true;
                runDir = newestRun(logFolder);
            } else {
                failed = true;
                notes << QStringLiteral("session %1 (%2) ended with status %3:\n%4")
                             .arg(sessions)
                             .arg(command.join(u' '))
                             .arg(out.status)
                             .arg(QString::fromUtf8(readBytes(sessionLog)));
            }
            if (sessions > 10 * (plannedKills + 1)) {
                failed = true;
                notes << u"too many sessions"_qs;
            }
        }
        ++t.runs;
        QStringList problems = failed ? QStringList{u"did not finish"_qs} : compareRunFolders(runDir, refRun);

        // run.log: every resume continued from the checkpoint the kill left, no completed
        // generation was lost or done twice, and at most the one in flight was redone.
        const RunLogSessions log = RunLogSessions::read(runDir + u"/run.log"_qs);
        t.torn += log.tornLines;
        std::map<int, int> completions;
        int lastCompleted = 0, redone = 0;
        for (std::size_t s = 0; s < log.sessions.size(); ++s) {
            const auto& session = log.sessions[s];
            if (session.resumedFrom >= 0) {
                if (session.resumedFrom < lastCompleted)
                    problems << QStringLiteral("resumed from generation %1 after generation %2 had been completed")
                                    .arg(session.resumedFrom)
                                    .arg(lastCompleted);
                // The killed session was working on the generation after its checkpoint.
                const auto& before = log.sessions[s - (s > 0 ? 1 : 0)];
                if (s > 0 && (before.evaluating || !before.completed.empty()))
                    ++redone;
                lastCompleted = session.resumedFrom;
            }
            for (int g : session.completed) {
                if (++completions[g] > 1)
                    problems << QStringLiteral("generation %1 was completed twice").arg(g);
                if (g != lastCompleted + 1)
                    problems << QStringLiteral("generation %1 completed after generation %2").arg(g).arg(lastCompleted);
                lastCompleted = g;
            }
        }
        if (!failed && (log.sessions.empty() || !log.sessions.back().finished))
            problems << u"run.log does not end with the run finished"_qs;
        t.redone += redone;
        const QStringList leftovers = failed ? QStringList() : saveLeftovers(runDir);
        t.leftovers += static_cast<int>(leftovers.size());
        if (problems.isEmpty())
            ++t.identical;
        std::printf("run %2d: %d kill(s), %d session(s): %s; %s%s\n", r, kills, sessions, qPrintable(notes.join(u", "_qs)),
                    problems.isEmpty() ? "identical" : "DIFFERENT", leftovers.isEmpty() ? "" : qPrintable(u" (left over: "_qs + leftovers.join(u' ') + u')'));
        for (const QString& p : problems)
            std::printf("    %s\n", qPrintable(p));
        std::fflush(stdout);
    }
    QStringList plans;
    for (const auto& [plan, n] : t.byPlan)
        plans << QStringLiteral("%1 %2").arg(n).arg(QLatin1StringView(planName(plan)));
    std::printf("%s: %d run(s), %d kill(s) (%s), %d resume(s), %d restart(s) before the first checkpoint; "
                "%d/%d identical to the uninterrupted run; %d generation(s) redone (at most the one in flight per kill); "
                "%d torn run.log line(s), %d QSaveFile leftover(s)\n",
                qPrintable(who), t.runs, t.kills, qPrintable(plans.join(u", "_qs)), t.resumes, t.restarts, t.identical, t.runs,
                t.redone, t.torn, t.leftovers);
    if (o.keep)
        std::printf("kept %s\n", qPrintable(root));
    return t.identical == t.runs ? 0 : 1;
}
