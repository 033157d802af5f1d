#include "core/evolve/summarychart.h"

#include "core/evolve/statistics.h"
#include "core/formats/textio.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <QFileInfo>
#include <algorithm>
#include <cmath>

namespace bebal {

namespace {

struct Point {
    double x, y;
};
struct Colour {
    int r, g, b;
};

// What the chart is drawn with; the SVG and the PNG implement it.
class Canvas {
public:
    virtual ~Canvas() = default;
    virtual void band(const std::vector<Point>& outline, Colour c, double opacity) = 0;
    virtual void polyline(const std::vector<Point>& points, Colour c, double width, bool dashed) = 0;
    virtual void text(double x, double y, const QString& text, double size, int anchor /* -1 left, 0 middle, 1 right */) = 0;
};

constexpr double kWidth = 900, kPanelHeight = 280, kLeft = 80, kRight = 24, kTop = 34, kBottom = 44;

double niceStep(double range)
{
    const double raw = range / 5;
    const double power = std::pow(10, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (raw <= m * power)
            return m * power;
    return 10 * power;
}

QString number(double v)
{
    return QString::number(std::abs(v) < 1e-9 ? 0.0 : v, 'g', 6);
}

/// The least-squares line through series `i`'s (0 min, 1 avg, 2 max) mean per generation.
stats::LinearFit trendOf(const SettingSummary& s, int i)
{
    std::vector<double> means;
    for (const auto& g : s.perGeneration)
        means.push_back(g[static_cast<size_t>(i)].mean);
    return stats::generationTrend(means);
}

void draw(Canvas& canvas, const std::vector<SettingSummary>& summaries)
{
    double lo = 0, hi = 1;
    bool first = true;
    auto include = [&](double v) {
        lo = first ? v : std::min(lo, v);
        hi = first ? v : std::max(hi, v);
        first = false;
    };
    for (const SettingSummary& s : summaries) {
        for (const auto& g : s.perGeneration)
            for (const MeanSd& m : g) {
                include(m.mean - m.sd);
                include(m.mean + m.sd);
            }
        if (s.perGeneration.size() >= 2) // the trend lines' ends stay on the chart
            for (int i = 0; i < 3; ++i) {
                include(trendOf(s, i).at(1));
                include(trendOf(s, i).at(static_cast<double>(s.perGeneration.size())));
            }
    }
    if (hi - lo < 1e-9) {
        lo -= 1;
        hi += 1;
    }
    const double step = niceStep(hi - lo);
    lo = std::floor(lo / step) * step;
    hi = std::ceil(hi / step) * step;
    const Colour axis{0, 0, 0}, grid{225, 225, 225};
    const Colour series[3] = {{150, 150, 150}, {0, 0, 0}, {80, 80, 80}};
    const Colour trend{40, 90, 200};
    const char* names[3] = {"min", "avg", "max"};
    for (size_t p = 0; p < summaries.size(); ++p) {
        const SettingSummary& s = summaries[p];
        const double top = static_cast<double>(p) * kPanelHeight + kTop, bottom = (static_cast<double>(p) + 1) * kPanelHeight - kBottom;
        const double left = kLeft, right = kWidth - kRight;
        const int last = std::max(2, s.generations);
        auto x = [&](double generation) { return left + (generation - 1) / (last - 1) * (right - left); };
        auto y = [&](double f) { return bottom - (f - lo) / (hi - lo) * (bottom - top); };
        canvas.text(left, top - 12, QStringLiteral("%1 (%2 run(s)): fitness per generation, mean ± sd").arg(s.label).arg(s.runs), 13, -1);
        for (double f = lo; f <= hi + step / 2; f += step) {
            canvas.polyline({{left, y(f)}, {right, y(f)}}, grid, 1, false);
            canvas.text(left - 6, y(f) + 4, number(f), 11, 1);
        }
        const int xStep = std::max(1, static_cast<int>(std::ceil(niceStep(std::max(1, last - 1)))));
        for (int g = 1; g <= last; g += (g == 1 && xStep > 1 ? xStep - 1 : xStep)) {
            canvas.polyline({{x(g), bottom}, {x(g), bottom + 4}}, axis, 1, false);
            canvas.text(x(g), bottom + 17, QString::number(g), 11, 0);
        }
        canvas.polyline({{left, top}, {left, bottom}, {right, bottom}}, axis, 1, false);
        canvas.text((left + right) / 2, bottom + 34, QStringLiteral("generation"), 11, 0);
        for (int i = 0; i < 3; ++i) {
            std::vector<Point> outline, mean;
            for (size_t g = 0; g < s.perGeneration.size(); ++g)
                outline.push_back({x(static_cast<double>(g) + 1), y(s.perGeneration[g][i].mean + s.perGeneration[g][i].sd)});
            for (size_t g = s.perGeneration.size(); g-- > 0;)
                outline.push_back({x(static_cast<double>(g) + 1), y(s.perGeneration[g][i].mean - s.perGeneration[g][i].sd)});
            for (size_t g = 0; g < s.perGeneration.size(); ++g)
                mean.push_back({x(static_cast<double>(g) + 1), y(s.perGeneration[g][i].mean)});
            if (mean.size() == 1) { // one generation: a short flat mark
                outline = {{x(1) - 4, outline[0].y}, {x(1) + 4, outline[0].y}, {x(1) + 4, outline[1].y}, {x(1) - 4, outline[1].y}};
                mean = {{x(1) - 4, mean[0].y}, {x(1) + 4, mean[0].y}};
            }
            canvas.band(outline, series[i], 0.18);
            canvas.polyline(mean, series[i], i == 1 ? 2 : 1.5, i != 1);
            // The thesis's linear trend of the mean, over all generations.
            if (s.perGeneration.size() >= 2) {
                const stats::LinearFit fit = trendOf(s, i);
                const double g0 = 1, g1 = static_cast<double>(s.perGeneration.size());
                canvas.polyline({{x(g0), y(fit.at(g0))}, {x(g1), y(fit.at(g1))}}, trend, 1, false);
            }
            const double lx = right - 170 + i * 58, ly = top + 4;
            canvas.polyline({{lx, ly}, {lx + 20, ly}}, series[i], i == 1 ? 2 : 1.5, i != 1);
            canvas.text(lx + 24, ly + 4, QString::fromLatin1(names[i]), 11, -1);
        }
        const double tx = right - 290, ty = top + 4;
        canvas.polyline({{tx, ty}, {tx + 20, ty}}, trend, 1, false);
        canvas.text(tx + 24, ty + 4, QStringLiteral("linear trend"), 11, -1);
    }
}

double totalHeight(const std::vector<SettingSummary>& summaries)
{
    return std::max<double>(1, static_cast<double>(summaries.size())) * kPanelHeight;
}

class SvgCanvas : public Canvas {
public:
    QString body;
    static QString colour(Colour c) { return QStringLiteral("rgb(%1,%2,%3)").arg(c.r).arg(c.g).arg(c.b); }
    static QString points(const std::vector<Point>& p)
    {
        QStringList out;
        for (const Point& q : p)
            out << QStringLiteral("%1,%2").arg(q.x, 0, 'f', 1).arg(q.y, 0, 'f', 1);
        return out.join(u' ');
    }
    void band(const std::vector<Point>& outline, Colour c, double opacity) override
    {
        body += QStringLiteral("<polygon points=\"%1\" fill=\"%2\" fill-opacity=\"%3\" stroke=\"none\"/>\n").arg(points(outline), colour(c)).arg(opacity);
    }
    void polyline(const std::vector<Point>& p, Colour c, double width, bool dashed) override
    {
        body += QStringLiteral("<polyline points=\"%1\" fill=\"none\" stroke=\"%2\" stroke-width=\"%3\"%4/>\n")
                    .arg(points(p), colour(c)).arg(width).arg(dashed ? QStringLiteral(" stroke-dasharray=\"6,4\"") : QString());
    }
    void text(double x, double y, const QString& t, double size, int anchor) override
    {
        const char* anchors[3] = {"start", "middle", "end"};
        QString escaped = t.toHtmlEscaped();
        body += QStringLiteral("<text x=\"%1\" y=\"%2\" font-family=\"sans-serif\" font-size=\"%3\" text-anchor=\"%4\">%5</text>\n")
                    .arg(x, 0, 'f', 1).arg(y, 0, 'f', 1).arg(size).arg(QString::fromLatin1(anchors[anchor + 1]), escaped);
    }
};

class PngCanvas : public Canvas {
public:
    explicit PngCanvas(int width, int height) : image(height, width, CV_8UC3, cv::Scalar(255, 255, 255)) {}
    cv::Mat image;
    static cv::Scalar colour(Colour c) { return cv::Scalar(c.b, c.g, c.r); }
    static std::vector<cv::Point> points(const std::vector<Point>& p)
    {
        std::vector<cv::Point> out;
        for (const Point& q : p)
            out.emplace_back(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
        return out;
    }
    void band(const std::vector<Point>& outline, Colour c, double opacity) override
    {
        cv::Mat overlay = image.clone();
        const std::vector<std::vector<cv::Point>> polygons{points(outline)};
        cv::fillPoly(overlay, polygons, colour(c), cv::LINE_AA);
        cv::addWeighted(overlay, opacity, image, 1 - opacity, 0, image);
    }
    void polyline(const std::vector<Point>& p, Colour c, double width, bool dashed) override
    {
        const int thickness = std::max(1, static_cast<int>(std::lround(width)));
        for (size_t i = 1; i < p.size(); ++i) {
            if (!dashed) {
                cv::line(image, points({p[i - 1]})[0], points({p[i]})[0], colour(c), thickness, cv::LINE_AA);
                continue;
            }
            // Dashes of 6 px with gaps of 4 px along the segment.
            const double dx = p[i].x - p[i - 1].x, dy = p[i].y - p[i - 1].y, length = std::hypot(dx, dy);
            for (double at = 0; at < length; at += 10) {
                const double end = std::min(length, at + 6);
                const Point a{p[i - 1].x + dx * at / length, p[i - 1].y + dy * at / length};
                const Point b{p[i - 1].x + dx * end / length, p[i - 1].y + dy * end / length};
                cv::line(image, points({a})[0], points({b})[0], colour(c), thickness, cv::LINE_AA);
            }
        }
    }
    void text(double x, double y, const QString& t, double size, int anchor) override
    {
        // Hershey fonts know ASCII only: '±' is written "+/-".
        QString ascii = t;
        ascii.replace(QStringLiteral("±"), QStringLiteral("+/-"));
        const std::string s = ascii.toLatin1().toStdString();
        const double scale = size / 26.0;
        int baseline = 0;
        const cv::Size extent = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
        const double left = anchor < 0 ? x : anchor == 0 ? x - extent.width / 2.0 : x - extent.width;
        cv::putText(image, s, cv::Point(static_cast<int>(left), static_cast<int>(y)), cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
};

} // namespace

std::optional<QString> writeBandChartSvg(const std::vector<SettingSummary>& summaries, const QString& path)
{
    SvgCanvas canvas;
    draw(canvas, summaries);
    const double height = totalHeight(summaries);
    const QString svg = QStringLiteral("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                                       "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%1\" height=\"%2\" viewBox=\"0 0 %1 %2\">\n"
                                       "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n%3</svg>\n")
                            .arg(kWidth).arg(height).arg(canvas.body);
    if (auto saved = saveText(path, svg); !saved)
        return saved.error();
    return std::nullopt;
}

std::optional<QString> writeBandChartPng(const std::vector<SettingSummary>& summaries, const QString& path)
{
    PngCanvas canvas(static_cast<int>(kWidth), static_cast<int>(totalHeight(summaries)));
    draw(canvas, summaries);
    std::vector<uchar> bytes;
    if (!cv::imencode(".png", canvas.image, bytes))
        return QStringLiteral("cannot encode the chart as PNG");
    if (auto saved = saveBytes(path, QByteArray(reinterpret_cast<const char*>(bytes.data()), static_cast<qsizetype>(bytes.size()))); !saved)
        return saved.error();
    return std::nullopt;
}

} // namespace bebal
