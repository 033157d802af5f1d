#include "app/cli/console.h"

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

void printDiagnostics(const Diagnostics& diagnostics)
{
    for (const Diagnostic& d : diagnostics)
        err(d.toString());
}

bool stdoutIsTerminal()
{
    return isatty(fileno(stdout)) != 0;
}

} // namespace bebal::cli
