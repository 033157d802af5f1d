#include "widgets/chartexport.h"

#include "core/formats/textio.h"

#include <QBuffer>
#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>

namespace bebal {

namespace {

void paintChart(QChartView& view, QPainter& painter, QSize size)
{
    QChart* chart = view.chart();
    const QSizeF shown = chart->size();
    chart->resize(size);
    chart->layout()->activate();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(QRectF(QPointF(0, 0), size), Qt::white);
    view.scene()->render(&painter, QRectF(QPointF(0, 0), size), QRectF(chart->pos(), size));
    chart->resize(shown);
    chart->layout()->activate();
}

} // namespace

ChartFormat chartFormatOf(const QString& path)
{
    return QFileInfo(path).suffix().compare(QStringLiteral("svg"), Qt::CaseInsensitive) == 0 ? ChartFormat::Svg : ChartFormat::Png;
}

std::optional<QString> exportChartImage(QChartView& view, const QString& path, ChartFormat format, QSize size, const QString& description)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (format == ChartFormat::Svg) {
        QSvgGenerator svg;
        svg.setOutputDevice(&buffer);
        svg.setSize(size);
        svg.setViewBox(QRect(QPoint(0, 0), size));
        svg.setTitle(view.chart()->title());
        svg.setDescription(description);
        QPainter painter;
        if (!painter.begin(&svg))
            return QCoreApplication::translate("bebal::ChartExport", "cannot draw the chart as SVG for '%1'").arg(path);
        paintChart(view, painter, size);
    } else {
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        {
            QPainter painter(&image);
            paintChart(view, painter, size);
        }
        if (!image.save(&buffer, "PNG"))
            return QCoreApplication::translate("bebal::ChartExport", "cannot encode the chart as PNG for '%1'").arg(path);
    }
    if (auto saved = saveBytes(path, bytes); !saved)
        return saved.error();
    return std::nullopt;
}

} // namespace bebal
