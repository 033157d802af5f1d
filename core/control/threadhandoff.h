#pragma once

// Hand-offs between threads through Qt's event queue, made visible to ThreadSanitizer.
//
// Debian's Qt is not built with ThreadSanitizer: QMutex and QWaitCondition synchronise through
// futexes that TSan cannot see, so the happens-before edge of a queued call (QCoreApplication::
// postEvent locks the receiver thread's event queue) is invisible, and so is QThread::wait()
// returning after the thread ended. TSan then reports the hand-off itself as a race (the
// functor written by the sender, read by the receiver). These helpers add the edges with TSan's
// annotations (__tsan_release/__tsan_acquire) or std::mutex (which TSan intercepts); in every
// other build they cost nothing more than the plain Qt calls. docs/reliability.md "Sanitizers".

#include <QMetaObject>
#include <QObject>
#include <utility>

#if defined(__SANITIZE_THREAD__)
#define BEBAL_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define BEBAL_TSAN 1
#endif
#endif
#ifdef BEBAL_TSAN
#include <sanitizer/tsan_interface.h>
#endif

class QThread;

namespace bebal {

/// Everything this thread did so far happens before a later tsanAcquire(address) on another
/// thread (TSan builds only).
inline void tsanRelease(const void* address)
{
#ifdef BEBAL_TSAN
    __tsan_release(const_cast<void*>(address));
#else
    (void)address;
#endif
}
/// See tsanRelease().
inline void tsanAcquire(const void* address)
{
#ifdef BEBAL_TSAN
    __tsan_acquire(const_cast<void*>(address));
#else
    (void)address;
#endif
}

/// A functor that Qt carries to another thread (QMetaObject::invokeMethod, queued). Qt moves
/// it into its slot object on the sending thread; the receiving thread calls it; whichever
/// thread drops the last reference destroys it. Each of these steps acquires what the one
/// before released, at the functor's own address, so what the sender wrote before posting
/// (the captures and what they point to) happens before the call, and the call before the
/// destruction.
template <class F>
class HandOff {
public:
    explicit HandOff(F f) : m_f(std::move(f)) { tsanRelease(this); }
    HandOff(const HandOff& other) : m_f((tsanAcquire(&other), other.m_f)) { tsanRelease(this); }
    HandOff(HandOff&& other) noexcept : m_f((tsanAcquire(&other), std::move(other.m_f))) { tsanRelease(this); }
    HandOff& operator=(const HandOff&) = delete;
    HandOff& operator=(HandOff&&) = delete;
    ~HandOff() { tsanAcquire(this); }

    void operator()()
    {
        tsanAcquire(this);
        m_f();
        tsanRelease(this);
    }

private:
    F m_f;
};

/// The first and the last member of a value type that queued signals carry from one thread to
/// another (Snapshot): Qt copies the argument on the emitting thread and the receiver reads,
/// copies and destroys that copy on its own. Copying or destroying a value acquires what every
/// earlier copy of a value of type `T` released when it was complete (one address per type).
template <class T>
struct CopyAcquire {
    CopyAcquire() = default;
    CopyAcquire(const CopyAcquire&) noexcept { tsanAcquire(&key); }
    CopyAcquire& operator=(const CopyAcquire&) noexcept
    {
        tsanAcquire(&key);
        return *this;
    }
    ~CopyAcquire() = default;
    static inline const char key = 0;
};
/// See CopyAcquire; the value's last member (destroyed first).
template <class T>
struct CopyRelease {
    CopyRelease() = default;
    CopyRelease(const CopyRelease&) noexcept { tsanRelease(&CopyAcquire<T>::key); }
    CopyRelease& operator=(const CopyRelease&) noexcept
    {
        tsanRelease(&CopyAcquire<T>::key);
        return *this;
    }
    ~CopyRelease() { tsanAcquire(&CopyAcquire<T>::key); }
};

/// For a slot that reads a value of type `T` a queued signal delivered by reference (no copy
/// made on this thread, which would acquire): call it before the first read. It acquires what
/// the copy Qt made on the emitting thread released when it was complete (see CopyAcquire).
template <class T>
void acquireQueuedCopy(const T&) noexcept
{
    tsanAcquire(&CopyAcquire<T>::key);
}

/// Runs `f` on `receiver`'s thread from its event loop (a queued call), with the hand-off
/// visible to ThreadSanitizer. `f` runs only if `receiver` still exists then.
template <class F>
void postTo(QObject* receiver, F f)
{
    QMetaObject::invokeMethod(receiver, HandOff<F>(std::move(f)), Qt::QueuedConnection);
}

/// Starts `thread` and returns once it runs (QThread::started was emitted on it): what Qt set
/// up for it first, its event dispatcher's wake-up descriptor included, is then visibly there
/// before anyone posts to it.
void startThread(QThread& thread);

/// Destroys `object`, which lives on `thread`, on that thread; ends the thread's event loop and
/// waits for the thread. Everything the thread did up to the object's destruction happens
/// before this returns. The thread must be running its event loop.
void stopThread(QThread& thread, QObject* object);

} // namespace bebal
