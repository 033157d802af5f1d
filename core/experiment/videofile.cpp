#include "core/experiment/videofile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace bebal {

struct VideoFile::Impl {
    cv::VideoWriter writer;
    QString path;
    cv::Mat bgr;
};

VideoFile::VideoFile(std::unique_ptr<Impl> impl, QString codec, QSize size)
    : m_impl(std::move(impl)), m_codec(std::move(codec)), m_size(size)
{
}

VideoFile::~VideoFile()
{
    if (m_impl && m_impl->writer.isOpened())
        m_impl->writer.release();
}

QStringList VideoFile::codecsFor(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == u"mp4")
        return {QStringLiteral("avc1"), QStringLiteral("mp4v")};
    if (suffix == u"avi")
        return {QStringLiteral("MJPG"), QStringLiteral("XVID")};
    return {};
}

std::expected<std::unique_ptr<VideoFile>, QString> VideoFile::open(const QString& path, QSize size, double fps)
{
    const QStringList codecs = codecsFor(path);
    if (codecs.isEmpty())
        return std::unexpected(QStringLiteral("%1: a video is written as .mp4 or .avi, not '.%2'").arg(path, QFileInfo(path).suffix()));
    if (size.width() < 16 || size.height() < 16 || size.width() % 2 || size.height() % 2 || size.width() > 7680 || size.height() > 4320)
        return std::unexpected(QStringLiteral("%1: the video size must be even numbers of pixels from 16 × 16 to 7680 × 4320, not %2 × %3")
                                   .arg(path).arg(size.width()).arg(size.height()));
    if (!(fps >= 0.1 && fps <= 240))
        return std::unexpected(QStringLiteral("%1: the frame rate must be 0.1 … 240 frames per second, not %2").arg(path).arg(fps));
    const QFileInfo info(path);
    if (!info.absoluteDir().exists())
        return std::unexpected(QStringLiteral("%1: the folder %2 does not exist").arg(path, QDir::toNativeSeparators(info.absolutePath())));
    auto impl = std::make_unique<Impl>();
    impl->path = path;
    const std::string file = QFile::encodeName(path).toStdString();
    for (const QString& c : codecs) {
        const QByteArray f = c.toLatin1();
        if (impl->writer.open(file, cv::VideoWriter::fourcc(f[0], f[1], f[2], f[3]), fps, cv::Size(size.width(), size.height()), true))
            return std::unique_ptr<VideoFile>(new VideoFile(std::move(impl), c, size));
    }
    QFile::remove(path); // a failed open may leave an empty file
    return std::unexpected(QStringLiteral("%1: none of the codecs %2 could be opened: this OpenCV (%3) has no encoder for them or cannot "
                                          "write there; try %4")
                               .arg(path, codecs.join(QStringLiteral(", ")), QString::fromLatin1(CV_VERSION),
                                    info.suffix().toLower() == u"mp4" ? QStringLiteral(".avi (Motion JPEG)") : QStringLiteral(".mp4")));
}

void VideoFile::writeBgrx(const unsigned char* pixels, qsizetype stride)
{
    // cv::Mat over the caller's pixels (no copy), then drop the fourth byte.
    const cv::Mat bgrx(m_size.height(), m_size.width(), CV_8UC4, const_cast<unsigned char*>(pixels), static_cast<size_t>(stride));
    cv::cvtColor(bgrx, m_impl->bgr, cv::COLOR_BGRA2BGR);
    m_impl->writer.write(m_impl->bgr);
    ++m_frames;
}

std::optional<QString> VideoFile::close()
{
    if (!m_impl->writer.isOpened())
        return QStringLiteral("%1: the video was already closed").arg(m_impl->path);
    m_impl->writer.release();
    const QFileInfo info(m_impl->path);
    if (!info.exists() || info.size() == 0)
        return QStringLiteral("%1: the encoder wrote nothing (disk full, or the folder is not writable?)").arg(m_impl->path);
    return std::nullopt;
}

std::optional<VideoFile::Probe> VideoFile::probe(const QString& path)
{
    cv::VideoCapture capture(QFile::encodeName(path).toStdString());
    if (!capture.isOpened())
        return std::nullopt;
    Probe p;
    p.size = QSize(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH)), static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT)));
    p.fps = capture.get(cv::CAP_PROP_FPS);
    cv::Mat frame;
    while (capture.read(frame))
        ++p.frames;
    return p;
}

} // namespace bebal
