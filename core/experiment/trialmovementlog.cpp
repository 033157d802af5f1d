#include "core/experiment/trialmovementlog.h"

#include "core/control/program.h"
#include "core/experiment/trial.h"
#include "core/sim/world.h"

#include <QDir>

namespace bebal {

TrialMovementLog::TrialMovementLog(QString folder, FileName fileName) : m_folder(std::move(folder)), m_fileName(std::move(fileName))
{
    if (!m_fileName)
        m_fileName = [](const QString& robot) { return robot + QStringLiteral("_movement.csv"); };
}

TrialMovementLog::~TrialMovementLog() = default;
TrialMovementLog::TrialMovementLog(TrialMovementLog&&) noexcept = default;
TrialMovementLog& TrialMovementLog::operator=(TrialMovementLog&&) noexcept = default;

bool TrialMovementLog::wanted(const TrialSetup& setup)
{
    if (!setup.program)
        return false;
    for (const RobotSpec& robot : setup.program->robots)
        if (robot.logMovement)
            return true;
    return false;
}

QString TrialMovementLog::safeName(const QString& robot)
{
    QString name = robot;
    for (QChar& c : name) {
        const bool plain = (c >= u'a' && c <= u'z') || (c >= u'A' && c <= u'Z') || (c >= u'0' && c <= u'9') || c == u'.' ||
                           c == u'-' || c == u'_';
        if (!plain)
            c = u'_';
    }
    // "." and ".." are not file names.
    if (name.isEmpty() || name == u"." || name == u"..")
        name.replace(u'.', u'_').prepend(u"robot"_qs);
    return name;
}

TrialMovementLog::Entry* TrialMovementLog::entryFor(const QString& robot)
{
    for (Entry& e : m_entries)
        if (e.robot == robot)
            return e.log ? &e : nullptr;
    // First time this robot is logged: open its file (a failure is remembered, and the robot skipped).
    Entry entry{robot, nullptr};
    if (!QDir().mkpath(m_folder)) {
        if (!m_error)
            m_error = QStringLiteral("cannot create the folder '%1'").arg(m_folder);
    } else if (auto log = MovementLog::open(QDir(m_folder).filePath(m_fileName(safeName(robot))))) {
        entry.log = std::move(*log);
    } else if (!m_error) {
        m_error = log.error();
    }
    m_entries.push_back(std::move(entry));
    return m_entries.back().log ? &m_entries.back() : nullptr;
}

std::optional<QString> TrialMovementLog::open(const TrialSetup& setup)
{
    if (setup.program) {
        for (const RobotSpec& robot : setup.program->robots)
            if (robot.logMovement)
                (void)entryFor(robot.name);
    }
    return m_error;
}

void TrialMovementLog::record(const Trial& trial)
{
    if (m_committed)
        return;
    const Program& program = *trial.setup().program;
    const World& world = trial.world();
    for (int i = 0; i < trial.controllerCount() && i < program.robots.size(); ++i) {
        const RobotSpec& spec = program.robots[i];
        if (!spec.logMovement)
            continue;
        if (Entry* e = entryFor(spec.name))
            e->log->write(world.time(), spec.name, world.robot(trial.setup().robotOfController[static_cast<size_t>(i)]),
                          trial.controller(i).activeBehaviourName());
    }
}

std::optional<QString> TrialMovementLog::commit()
{
    m_committed = true;
    for (Entry& e : m_entries) {
        if (!e.log)
            continue;
        if (auto error = e.log->commit(); error && !m_error)
            m_error = error;
    }
    return m_error;
}

QStringList TrialMovementLog::paths() const
{
    QStringList out;
    for (const Entry& e : m_entries)
        if (e.log)
            out << e.log->path();
    return out;
}

} // namespace bebal
