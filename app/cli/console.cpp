#include "app/cli/console.h"

#include "core/sim/scenebuilder.h"

#include <cstdio>
#include <unistd.h>

namespace bebal::cli {

void out(const QString& line)
{
    const QByteArray bytes = line.toUtf8();
    std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}

void err(const QString& line)
{
    const QByteArray bytes = line.toUtf8();
    std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stderr);
    std::fputc('\n', stderr);
}

void printDiagnostics(const Diagnostics& diagnostics, bool briefNotes)
{
    QStringList accepted;
    const Diagnostic* first = nullptr;
    for (const Diagnostic& d : diagnostics) {
        if (briefNotes && d.severity == Diagnostic::Severity::Note && d.message.contains(QLatin1String(SceneBuilder::kAcceptedSetting))) {
            accepted << d.message.section(u'\'', 1, 1);
            first = first ? first : &d;
            continue;
        }
        err(d.toString());
    }
    if (first) {
        Diagnostic summary = *first;
        summary.message = QStringLiteral("%1 Stage GUI, pacing or threading setting(s) accepted and not needed here (%2); "
                                         "bebal validate lists each one")
                              .arg(accepted.size()).arg(accepted.join(QStringLiteral(", ")));
        err(summary.toString());
    }
}

bool stdoutIsTerminal()
{
    return isatty(fileno(stdout)) != 0;
}

} // namespace bebal::cli
