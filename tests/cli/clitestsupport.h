#pragma once
// What the scenario tests share: running the real `bebal` binary (BEBAL_CLI, set by CMake) and
// reaching files in the source tree (BEBAL_SOURCE_DIR).

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTest>

#include <functional>

namespace clitest {

struct Result {
    int exitCode = -1; ///< -1: it did not finish within five minutes (or did not start)
    QString out;
    QString err;
};

/// Runs `bebal args…` in `workDir` (the test's own directory if empty) and waits for it.
/// `childSetup`, if given, runs in the child before exec (e.g. to set a resource limit).
inline Result bebal(const QStringList& args, const QString& workDir = {}, const std::function<void()>& childSetup = {})
{
    QProcess p;
    if (!workDir.isEmpty())
        p.setWorkingDirectory(workDir);
    if (childSetup)
        p.setChildProcessModifier(childSetup);
    p.start(QStringLiteral(BEBAL_CLI), args);
    if (!p.waitForFinished(300000))
        return {};
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

/// A path in the source tree, e.g. source("examples/gripper/gripper.exp").
inline QString source(const char* relative) { return QStringLiteral(BEBAL_SOURCE_DIR "/") + QLatin1String(relative); }

/// Writes `text` to `path` (a test failure if it cannot).
inline void write(const QString& path, const QByteArray& text)
{
    QFile f(path);
    QVERIFY2(f.open(QIODevice::WriteOnly), qPrintable(path));
    f.write(text);
}

/// Copies an example folder (examples/NAME) into `dir` (as dir/examples/NAME), so a test can
/// write logs beside it; its worlds find Bebal's own includes by name (the search path).
inline void copyExample(const QString& dir, const char* example)
{
    const QString from = source("examples/") + QLatin1String(example);
    const QString to = dir + QStringLiteral("/examples/") + QLatin1String(example);
    QDir().mkpath(to);
    for (const QString& f : QDir(from).entryList(QDir::Files))
        QVERIFY(QFile::copy(from + u'/' + f, to + u'/' + f));
}

} // namespace clitest
