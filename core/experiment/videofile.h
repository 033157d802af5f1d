#pragma once

#include <QSize>
#include <QString>
#include <QStringList>
#include <expected>
#include <memory>
#include <optional>

namespace bebal {

/// A video being written with OpenCV's VideoWriter (videoio; FFmpeg or GStreamer underneath).
/// The codec is the first of the container's candidates this machine can open: `.mp4` tries
/// H.264 (`avc1`), then MPEG-4 part 2 (`mp4v`); `.avi` tries Motion JPEG (`MJPG`), then Xvid
/// (`XVID`). Frames are 8-bit BGR, all of the size given. Not thread-safe; one thread at a time.
class VideoFile {
public:
    /// The four-character codes tried for `path`'s suffix, in order (empty for other suffixes).
    [[nodiscard]] static QStringList codecsFor(const QString& path);
    /// Opens `path` for `size` (both even, at least 16 × 16) at `fps` (0.1 … 240) frames per
    /// second. An error names the file and what was tried ("… none of avc1, mp4v could be
    /// opened: this OpenCV has no encoder for them; try .avi").
    [[nodiscard]] static std::expected<std::unique_ptr<VideoFile>, QString> open(const QString& path, QSize size, double fps);
    ~VideoFile();
    VideoFile(const VideoFile&) = delete;
    VideoFile& operator=(const VideoFile&) = delete;

    /// The codec in use ("avc1", "mp4v", "MJPG", "XVID").
    [[nodiscard]] const QString& codec() const { return m_codec; }
    [[nodiscard]] QSize size() const { return m_size; }
    [[nodiscard]] int frames() const { return m_frames; }
    /// Appends a frame: `size().height()` rows of `size().width()` pixels, 4 bytes each in
    /// memory order B, G, R, X (QImage::Format_RGB32 on a little-endian machine), `stride`
    /// bytes apart.
    void writeBgrx(const unsigned char* pixels, qsizetype stride);
    /// Finishes the file; an error if the writer failed. Nothing can be written after it.
    [[nodiscard]] std::optional<QString> close();

    /// Frame count and size of an existing video as OpenCV reads it back (counting the frames
    /// decoded, not the container's claim); nullopt if it cannot be opened. For tests and checks.
    struct Probe {
        int frames = 0;
        QSize size;
        double fps = 0;
    };
    [[nodiscard]] static std::optional<Probe> probe(const QString& path);

private:
    struct Impl;
    VideoFile(std::unique_ptr<Impl> impl, QString codec, QSize size);
    std::unique_ptr<Impl> m_impl;
    QString m_codec;
    QSize m_size;
    int m_frames = 0;
};

} // namespace bebal
