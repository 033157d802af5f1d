#include "resultschart.h"

#include <QFont>
#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace bebal::bench {

bool drawFitnessChart(const std::vector<GenerationStats>& history, const QString& title, const QString& pngPath)
{
    const int width = 900, height = 520;
    const QRectF plot(70, 50, width - 100, height - 110);
    QImage image(width, height, QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    QFont font(QStringLiteral("DejaVu Sans"), 10);
    p.setFont(font);
    double top = 100;
    for (const GenerationStats& g : history)
        top = std::max(top, g.maxFitness);
    // A round axis maximum: 1, 2 or 5 times a power of ten.
    const double magnitude = std::pow(10.0, std::floor(std::log10(top)));
    double axis = magnitude;
    for (double f : {1.0, 2.0, 5.0, 10.0})
        if (f * magnitude >= top) {
            axis = f * magnitude;
            break;
        }
    const int generations = std::max<int>(1, static_cast<int>(history.size()) - 1);
    auto toPoint = [&](int g, double v) {
        return QPointF(plot.left() + plot.width() * g / generations, plot.bottom() - plot.height() * v / axis);
    };
    p.setPen(QPen(QColor(225, 225, 225), 1));
    for (int i = 0; i <= 5; ++i) {
        const double y = plot.bottom() - plot.height() * i / 5;
        p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        p.setPen(Qt::black);
        p.drawText(QRectF(0, y - 8, plot.left() - 8, 16), Qt::AlignRight | Qt::AlignVCenter, QString::number(axis * i / 5, 'g', 4));
        p.setPen(QPen(QColor(225, 225, 225), 1));
    }
    p.setPen(Qt::black);
    // Generations are numbered from 1, as in the thesis and every log (point g is generation g + 1).
    for (int g = 0; g <= generations; g += std::max(1, generations / 10)) {
        const QPointF at = toPoint(g, 0);
        p.drawText(QRectF(at.x() - 20, plot.bottom() + 4, 40, 16), Qt::AlignCenter, QString::number(g + 1));
    }
    p.drawRect(plot);
    p.drawText(QRectF(0, height - 30, width, 20), Qt::AlignCenter, QStringLiteral("generation"));
    p.save();
    p.translate(16, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-60, -10, 120, 20), Qt::AlignCenter, QStringLiteral("fitness"));
    p.restore();
    QFont bold = font;
    bold.setBold(true);
    bold.setPointSize(12);
    p.setFont(bold);
    p.drawText(QRectF(0, 12, width, 24), Qt::AlignCenter, title);
    p.setFont(font);

    struct Series { double GenerationStats::*value; QColor colour; Qt::PenStyle style; const char* name; };
    const Series series[] = {{&GenerationStats::minFitness, QColor(170, 170, 170), Qt::DashLine, "min"},
                             {&GenerationStats::avgFitness, Qt::black, Qt::SolidLine, "average"},
                             {&GenerationStats::maxFitness, QColor(90, 90, 90), Qt::DashLine, "max"}};
    int legend = 0;
    for (const Series& s : series) {
        QPainterPath path;
        for (size_t g = 0; g < history.size(); ++g) {
            const QPointF pt = toPoint(static_cast<int>(g), history[g].*s.value);
            if (g == 0)
                path.moveTo(pt);
            else
                path.lineTo(pt);
        }
        p.setPen(QPen(s.colour, 2, s.style));
        p.drawPath(path);
        const QPointF at(plot.left() + 12 + 110 * legend++, plot.top() + 14);
        p.drawLine(at, at + QPointF(30, 0));
        p.setPen(Qt::black);
        p.drawText(at + QPointF(36, 5), QString::fromLatin1(s.name));
    }
    p.end();
    return image.save(pngPath);
}

} // namespace bebal::bench
