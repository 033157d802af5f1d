#pragma once

// Shared by the libFuzzer targets (tests/fuzz/fuzz_*.cpp, built with -DBEBAL_FUZZ=ON) and by
// tests/formats/tst_fuzzregressions.cpp, which compiles the same target sources with
// BEBAL_FUZZ_NO_MAIN and replays tests/data/fuzz/<target>/* through the same entry points.

#include <QByteArray>
#include <QByteArrayView>
#include <QDir>
#include <QFile>
#include <QList>
#include <QString>
#include <QTemporaryDir>

#include <cstdio>
#include <cstdlib>

namespace bebal::fuzz {

/// One file of a multi-file fuzz input.
struct InputFile {
    QString name;   ///< empty for the first (main) file
    QByteArray data;
};

/// Splits a fuzz input into files: the main file, then one file per line
/// `#%file NAME` (the marker line itself belongs to no file). The marker starts with '#', a
/// comment in world, cfg and var syntax, so an input whose marker got mutated still parses.
[[nodiscard]] inline QList<InputFile> splitFiles(QByteArrayView input)
{
    static constexpr QByteArrayView kMarker("#%file ");
    QList<InputFile> files{InputFile{}};
    qsizetype pos = 0;
    while (pos <= input.size()) {
        qsizetype end = input.indexOf('\n', pos);
        const bool last = end < 0;
        if (last)
            end = input.size();
        const QByteArrayView line = input.sliced(pos, end - pos);
        if (line.startsWith(kMarker)) {
            files.append(InputFile{QString::fromUtf8(line.sliced(kMarker.size())).trimmed(), {}});
        } else {
            files.last().data += line;
            if (!last)
                files.last().data += '\n';
        }
        if (last)
            break;
        pos = end + 1;
    }
    return files;
}

/// A scratch folder for the targets whose loaders read only from disk: on /dev/shm when it
/// exists (no disk writes per execution), removed at exit. One per process.
[[nodiscard]] inline const QString& scratchDirectory()
{
    static QTemporaryDir dir(QDir(QStringLiteral("/dev/shm")).exists() ? QStringLiteral("/dev/shm/bebal-fuzz-XXXXXX")
                                                                        : QDir::tempPath() + QStringLiteral("/bebal-fuzz-XXXXXX"));
    static const QString path = dir.path();
    if (!dir.isValid()) {
        std::fprintf(stderr, "fuzz: cannot make a scratch folder\n");
        std::abort();
    }
    return path;
}

/// Empties the scratch folder (every file an earlier execution left).
inline void clearScratch()
{
    QDir dir(scratchDirectory());
    for (const QString& name : dir.entryList(QDir::Files | QDir::Hidden | QDir::System))
        dir.remove(name);
}

/// Writes `data` to `scratchDirectory()/name` and returns the path.
inline QString writeScratch(const QString& name, QByteArrayView data)
{
    const QString path = scratchDirectory() + u'/' + name;
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(data.data(), data.size()) != data.size()) {
        std::fprintf(stderr, "fuzz: cannot write %s\n", qPrintable(path));
        std::abort();
    }
    return path;
}

/// A broken invariant of a loader (a round trip that loses data, a diagnostic outside the text):
/// reported like a crash, so libFuzzer saves the input and the regression test fails.
inline void require(bool condition, const char* what)
{
    if (!condition) {
        std::fprintf(stderr, "fuzz: invariant broken: %s\n", what);
        std::abort();
    }
}

} // namespace bebal::fuzz

#ifndef BEBAL_FUZZ_NO_MAIN
/// Defines libFuzzer's entry point for a target whose work is `function(QByteArrayView)`.
#define BEBAL_FUZZ_TARGET(function)                                                    \
    extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)            \
    {                                                                                  \
        function(QByteArrayView(reinterpret_cast<const char*>(data), qsizetype(size))); \
        return 0;                                                                      \
    }
#else
#define BEBAL_FUZZ_TARGET(function)
#endif
