#include "core/experiment/movementlog.h"

#include "core/formats/textio.h"
#include "core/sim/simrobot.h"

#include <QSaveFile>
#include <QTextStream>

#include <numbers>

namespace bebal {

MovementLog::MovementLog(QString path) : m_path(std::move(path)), m_file(std::make_unique<QSaveFile>(m_path)) {}

MovementLog::~MovementLog() = default;

std::expected<std::unique_ptr<MovementLog>, QString> MovementLog::open(const QString& path)
{
    std::unique_ptr<MovementLog> log(new MovementLog(path));
    if (!log->m_file->open(QIODevice::WriteOnly | QIODevice::Text))
        return std::unexpected(QStringLiteral("cannot write '%1': %2").arg(path, log->m_file->errorString()));
    log->m_out = std::make_unique<QTextStream>(log->m_file.get());
    *log->m_out << header() << '\n';
    return log;
}

QString MovementLog::header() { return QStringLiteral("time,robot,x,y,heading,behaviour"); }

void MovementLog::write(double time, const QString& name, const SimRobot& robot, const QString& behaviour)
{
    if (m_committed)
        return;
    QTextStream& out = *m_out;
    out << QString::number(time, 'f', 3) << ',' << name << ',' << QString::number(robot.position().x, 'f', 4) << ','
        << QString::number(robot.position().y, 'f', 4) << ',' << QString::number(robot.heading() * 180.0 / std::numbers::pi, 'f', 2)
        << ',' << behaviour << '\n';
    ++m_rows;
}

std::optional<QString> MovementLog::commit()
{
    if (m_committed)
        return std::nullopt;
    m_committed = true;
    m_out->flush();
    if (auto committed = commitSaveFile(*m_file, m_path, m_out->status() == QTextStream::Ok); !committed)
        return committed.error();
    return std::nullopt;
}

} // namespace bebal
