#include "core/sim/scenesummary.h"

#include <QMap>
#include <cmath>
#include <numbers>

namespace bebal {

namespace {

QString metres(double v)
{
    // 16, 0.5, 2.25: as few digits as say it exactly to the centimetre.
    return QString::number(std::round(v * 100) / 100, 'g', 8);
}

QString degrees(double radians)
{
    const double deg = std::remainder(radians * 180 / std::numbers::pi, 360.0);
    return QString::number(std::round(deg * 10) / 10, 'g', 8) + u'°';
}

QString plural(qsizetype n, const QString& one, const QString& many)
{
    return QStringLiteral("%1 %2").arg(n).arg(n == 1 ? one : many);
}

} // namespace

QString describeDevices(const RobotSpecScene& r)
{
    QStringList parts;
    if (r.sonar.present)
        parts << QStringLiteral("sonar %1 × %2–%3 m").arg(r.sonar.beams.size()).arg(metres(r.sonar.minRange), metres(r.sonar.maxRange));
    if (r.laser.present)
        parts << QStringLiteral("laser %1 %2 beams %3–%4 m").arg(degrees(r.laser.fov)).arg(r.laser.samples).arg(metres(r.laser.minRange), metres(r.laser.maxRange));
    if (r.camera.present)
        parts << QStringLiteral("camera %1 %2 m").arg(degrees(r.camera.fov), metres(r.camera.range));
    if (r.gripper.present)
        parts << QStringLiteral("gripper");
    return parts.isEmpty() ? QStringLiteral("no sensors") : parts.join(QStringLiteral(", "));
}

QStringList describeScene(const Scene& scene, const QString& displayName, int maxRobots)
{
    QStringList lines;
    int movable = 0;
    for (const ObjectSpec& o : scene.objects)
        movable += o.movable ? 1 : 0;
    lines << QStringLiteral("%1: %2, %3, %4, %5 × %6 m (Stage %7 syntax)")
                 .arg(displayName, plural(scene.robots.size(), QStringLiteral("robot"), QStringLiteral("robots")),
                      plural(scene.objects.size(), QStringLiteral("object"), QStringLiteral("objects")),
                      plural(scene.zones.size(), QStringLiteral("zone"), QStringLiteral("zones")), metres(scene.size.x), metres(scene.size.y))
                 .arg(scene.stageVersion);
    for (qsizetype i = 0; i < scene.robots.size() && i < maxRobots; ++i) {
        const RobotSpecScene& r = scene.robots[i];
        const QString alias = r.stageName != r.name ? QStringLiteral(" (%1)").arg(r.stageName) : QString();
        lines << QStringLiteral("  robot %1%2 at (%3, %4) %5: %6")
                     .arg(r.name, alias, metres(r.position.x), metres(r.position.y), degrees(r.heading), describeDevices(r));
    }
    if (scene.robots.size() > maxRobots) {
        QMap<QString, int> rest;
        for (qsizetype i = maxRobots; i < scene.robots.size(); ++i)
            ++rest[describeDevices(scene.robots[i])];
        for (auto it = rest.cbegin(); it != rest.cend(); ++it)
            lines << QStringLiteral("  … and %1 with %2").arg(plural(it.value(), QStringLiteral("more robot"), QStringLiteral("more robots")), it.key());
    }
    if (movable > 0)
        lines << QStringLiteral("  %1 movable (gripper_return 1)").arg(plural(movable, QStringLiteral("object is"), QStringLiteral("objects are")));
    for (const BitmapSpec& b : scene.bitmaps)
        lines << QStringLiteral("  bitmap %1 (%2): %3 × %4 px as %5 × %6 m, %7 wall edges")
                     .arg(b.path, b.model).arg(b.pixelWidth).arg(b.pixelHeight).arg(metres(b.size.x), metres(b.size.y)).arg(b.edges);
    for (const ZoneSpec& z : scene.zones)
        lines << QStringLiteral("  zone %1 (ZONE_%2) at (%3, %4), %5 × %6 m")
                     .arg(z.name, z.name.toUpper(), metres(z.position.x), metres(z.position.y), metres(z.size.x), metres(z.size.y));
    return lines;
}

} // namespace bebal
