#include "core/sim/colours.h"

#include <QStringList>

namespace bebal {

namespace {

struct Named {
    const char* name;
    std::uint32_t rgb;
};

// The X11 colours worlds commonly use (Stage looks them up in rgb.txt).
constexpr Named kColours[] = {
    {"black", 0x000000},     {"white", 0xFFFFFF},        {"red", 0xFF0000},         {"green", 0x00FF00},
    {"blue", 0x0000FF},      {"yellow", 0xFFFF00},       {"cyan", 0x00FFFF},        {"magenta", 0xFF00FF},
    {"orange", 0xFFA500},    {"purple", 0xA020F0},       {"brown", 0xA52A2A},       {"pink", 0xFFC0CB},
    {"gray", 0xBEBEBE},      {"grey", 0xBEBEBE},         {"darkgray", 0xA9A9A9},    {"darkgrey", 0xA9A9A9},
    {"lightgray", 0xD3D3D3}, {"lightgrey", 0xD3D3D3},    {"darkgreen", 0x006400},   {"darkblue", 0x00008B},
    {"darkred", 0x8B0000},   {"navy", 0x000080},         {"gold", 0xFFD700},        {"violet", 0xEE82EE},
    {"maroon", 0xB03060},    {"khaki", 0xF0E68C},        {"beige", 0xF5F5DC},       {"tan", 0xD2B48C},
    {"salmon", 0xFA8072},    {"coral", 0xFF7F50},        {"turquoise", 0x40E0D0},   {"orchid", 0xDA70D6},
    {"limegreen", 0x32CD32}, {"forestgreen", 0x228B22},  {"skyblue", 0x87CEEB},     {"steelblue", 0x4682B4},
    {"royalblue", 0x4169E1}, {"lightblue", 0xADD8E6},    {"darkorange", 0xFF8C00},  {"orangered", 0xFF4500},
    {"firebrick", 0xB22222}, {"chocolate", 0xD2691E},    {"sienna", 0xA0522D},      {"darkslategray", 0x2F4F4F},
    {"dimgray", 0x696969},   {"dimgrey", 0x696969},      {"slategray", 0x708090},   {"lightgreen", 0x90EE90},
    {"seagreen", 0x2E8B57},  {"darkolivegreen", 0x556B2F}, {"olivedrab", 0x6B8E23}, {"yellowgreen", 0x9ACD32},
    {"springgreen", 0x00FF7F}, {"lawngreen", 0x7CFC00},  {"chartreuse", 0x7FFF00},  {"darkviolet", 0x9400D3},
    {"hotpink", 0xFF69B4},   {"deeppink", 0xFF1493},     {"tomato", 0xFF6347},      {"goldenrod", 0xDAA520},
    {"darkgoldenrod", 0xB8860B}, {"peru", 0xCD853F},     {"wheat", 0xF5DEB3},       {"lightyellow", 0xFFFFE0},
    {"lightcyan", 0xE0FFFF}, {"darkcyan", 0x008B8B},     {"darkmagenta", 0x8B008B}, {"midnightblue", 0x191970},
    {"dodgerblue", 0x1E90FF}, {"deepskyblue", 0x00BFFF}, {"cornflowerblue", 0x6495ED}, {"cadetblue", 0x5F9EA0},
    {"aquamarine", 0x7FFFD4}, {"slateblue", 0x6A5ACD},   {"ivory", 0xFFFFF0},       {"snow", 0xFFFAFA},
    {"lavender", 0xE6E6FA},  {"plum", 0xDDA0DD},         {"thistle", 0xD8BFD8},     {"navyblue", 0x000080},
};

/// X11's numbered shades (red1 … red4): the colour at 100, 93.2, 80.4 and 54.5 percent.
constexpr int kShade[4] = {255, 238, 205, 139};

} // namespace

std::optional<std::uint32_t> colourFromName(const QString& name)
{
    QString key = name.toLower();
    key.remove(u' ');
    for (const Named& c : kColours)
        if (key == QLatin1String(c.name))
            return c.rgb;
    // grayN / greyN: N percent of white.
    for (const char* prefix : {"gray", "grey"}) {
        if (key.startsWith(QLatin1String(prefix))) {
            bool ok = false;
            const int percent = key.mid(4).toInt(&ok);
            if (ok && percent >= 0 && percent <= 100) {
                const auto v = static_cast<std::uint32_t>((percent * 255 + 50) / 100);
                return (v << 16) | (v << 8) | v;
            }
            return std::nullopt;
        }
    }
    // nameN, N = 1 … 4 (e.g. "green4", "orange3").
    if (key.size() > 1 && key.back() >= u'1' && key.back() <= u'4') {
        const int shade = kShade[key.back().unicode() - u'1'];
        const QString base = key.left(key.size() - 1);
        for (const Named& c : kColours) {
            if (base != QLatin1String(c.name))
                continue;
            auto scale = [&](std::uint32_t v) { return (v * static_cast<std::uint32_t>(shade) + 127) / 255; };
            return (scale((c.rgb >> 16) & 0xFF) << 16) | (scale((c.rgb >> 8) & 0xFF) << 8) | scale(c.rgb & 0xFF);
        }
    }
    return std::nullopt;
}

bool isRandomColourName(const QString& name)
{
    QString key = name.toLower();
    key.remove(u' ');
    return key == QLatin1String("random");
}

std::uint32_t randomColour(const QString& modelName)
{
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const char byte : modelName.toUtf8()) {
        h ^= static_cast<unsigned char>(byte);
        h *= 0x100000001b3ULL;
    }
    // FNV's low bits mix poorly for short names that differ in their last character ("r1",
    // "r2"): a final avalanche (splitmix64's) spreads every input bit over the whole word.
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebULL;
    h ^= h >> 31;
    // HSV → RGB in integers: hue in 0 … 1535 (six sextants of 256), s and v in 0 … 255.
    const auto hue = static_cast<std::uint32_t>(h % 1536);
    const auto sat = static_cast<std::uint32_t>(153 + (h >> 16) % 90);  // 60 … 95 %
    const auto val = static_cast<std::uint32_t>(179 + (h >> 32) % 64);  // 70 … 95 %
    const std::uint32_t f = hue % 256;
    const std::uint32_t p = val * (255 - sat) / 255;
    const std::uint32_t q = val * (255 - sat * f / 255) / 255;
    const std::uint32_t t = val * (255 - sat * (255 - f) / 255) / 255;
    std::uint32_t r = 0, g = 0, b = 0;
    switch (hue / 256) {
    case 0: r = val; g = t; b = p; break;
    case 1: r = q; g = val; b = p; break;
    case 2: r = p; g = val; b = t; break;
    case 3: r = p; g = q; b = val; break;
    case 4: r = t; g = p; b = val; break;
    default: r = val; g = p; b = q; break;
    }
    return (r << 16) | (g << 8) | b;
}

QStringList colourNames()
{
    QStringList names;
    for (const Named& c : kColours)
        names << QLatin1String(c.name);
    return names;
}

} // namespace bebal
