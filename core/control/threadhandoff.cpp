#include "core/control/threadhandoff.h"

#include <QThread>
#include <condition_variable>
#include <mutex>

namespace bebal {

namespace {

/// A flag one thread raises and another waits for, through std::mutex and
/// std::condition_variable: TSan sees the edge.
class Signal {
public:
    void raise()
    {
        const std::lock_guard lock(m_mutex);
        m_raised = true;
        m_changed.notify_all();
    }
    void wait()
    {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [this] { return m_raised; });
    }

private:
    std::mutex m_mutex;
    std::condition_variable m_changed;
    bool m_raised = false;
};

} // namespace

void startThread(QThread& thread)
{
    Signal running;
    const QMetaObject::Connection c =
        QObject::connect(&thread, &QThread::started, &thread, [&running] { running.raise(); }, Qt::DirectConnection);
    thread.start();
    running.wait();
    QObject::disconnect(c);
}

void stopThread(QThread& thread, QObject* object)
{
    Signal destroyed;
    // Runs at the end of the object's destruction, on its thread (~QObject emits destroyed()).
    QObject::connect(object, &QObject::destroyed, object, [&destroyed] { destroyed.raise(); }, Qt::DirectConnection);
    postTo(object, [object] { object->deleteLater(); });
    destroyed.wait();
    thread.quit();
    thread.wait();
}

} // namespace bebal
