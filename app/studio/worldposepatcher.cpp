#include "app/studio/worldposepatcher.h"

#include "core/formats/worldfile.h"

#include <QHash>
#include <algorithm>
#include <cmath>

namespace bebal {

namespace {

/// One top-level model block as the patcher sees it.
struct Block {
    QString name;
    qsizetype nameEnd = -1;      ///< offset just after the name's closing quote
    qsizetype poseOpen = -1;     ///< offset of the pose tuple's '['
    qsizetype poseClose = -1;    ///< offset of its ']'
    QStringList poseValues;      ///< values as written
};

struct Edit {
    qsizetype from = 0;
    qsizetype to = 0; ///< exclusive
    QString text;
};

} // namespace

QString WorldPosePatcher::formatNumber(double value, int decimals)
{
    if (!std::isfinite(value))
        value = 0;
    QString s = QString::number(value, 'f', decimals);
    if (s.contains(u'.')) {
        while (s.endsWith(u'0'))
            s.chop(1);
        if (s.endsWith(u'.'))
            s.chop(1);
    }
    if (s == QStringLiteral("-0"))
        s = QStringLiteral("0");
    return s;
}

std::expected<PatchedWorld, Diagnostics> WorldPosePatcher::patch(const QString& text, const QString& fileName, const QList<ModelPose>& poses)
{
    auto tokens = WorldFile::tokenize(text, fileName);
    if (!tokens)
        return std::unexpected(tokens.error());

    // Token positions are line/column (UTF-16 units); turn them into offsets.
    QList<qsizetype> lineStart{0};
    for (qsizetype i = 0; i < text.size(); ++i)
        if (text[i] == u'\n')
            lineStart.append(i + 1);
    const bool bom = !text.isEmpty() && text[0] == QChar(0xFEFF);
    auto offsetOf = [&](const WorldToken& t) {
        return lineStart[t.line - 1] + t.column - 1 + (bom && t.line == 1 ? 1 : 0);
    };

    QList<Block> blocks;
    const QList<WorldToken>& tk = *tokens;
    int depth = 0;
    bool inDefine = false;   ///< the top-level block being read is a define's body
    int threeValuePoses = 0; ///< Stage 2.x writes [x y a]; new poses follow the file's habit
    int fourValuePoses = 0;
    for (qsizetype i = 0; i < tk.size(); ++i) {
        const WorldToken& t = tk[i];
        using K = WorldToken::Kind;
        if (t.kind == K::OpenParen) {
            if (depth == 0) {
                // `type (` or `define NAME BASE (`.
                inDefine = i >= 3 && tk[i - 3].kind == K::Word && tk[i - 3].text == QStringLiteral("define");
                if (!inDefine)
                    blocks.append(Block{});
            }
            ++depth;
            continue;
        }
        if (t.kind == K::CloseParen) {
            if (--depth < 0)
                return std::unexpected(Diagnostics{makeError(fileName, t.line, t.column, QStringLiteral("')' without a matching '('"))});
            continue;
        }
        if (t.kind == K::OpenBracket) {
            // Skip the tuple (poses are handled at their name below).
            while (i < tk.size() && tk[i].kind != K::CloseBracket)
                ++i;
            continue;
        }
        if (t.kind != K::Word || depth != 1 || inDefine || blocks.isEmpty())
            continue;
        Block& b = blocks.back();
        if (t.text == QStringLiteral("name") && i + 1 < tk.size() && tk[i + 1].kind == K::String) {
            b.name = tk[i + 1].text;
            const qsizetype quote = offsetOf(tk[i + 1]);
            b.nameEnd = quote + tk[i + 1].text.size() + 2;
        } else if (t.text == QStringLiteral("pose") && i + 1 < tk.size() && tk[i + 1].kind == K::OpenBracket) {
            qsizetype j = i + 2;
            QStringList values;
            while (j < tk.size() && tk[j].kind != K::CloseBracket && tk[j].isValue())
                values << tk[j++].text;
            if (j >= tk.size() || tk[j].kind != K::CloseBracket)
                continue;
            b.poseOpen = offsetOf(tk[i + 1]);
            b.poseClose = offsetOf(tk[j]);
            b.poseValues = values;
            (values.size() == 3 ? threeValuePoses : fourValuePoses) += values.size() >= 3 ? 1 : 0;
        }
    }
    if (depth != 0) {
        const WorldToken& last = tk.back();
        return std::unexpected(Diagnostics{makeError(fileName, last.line, last.column, QStringLiteral("'(' without a matching ')' before the end of the file"))});
    }

    QHash<QString, int> byName;
    for (int i = 0; i < blocks.size(); ++i)
        if (!blocks[i].name.isEmpty() && !byName.contains(blocks[i].name))
            byName.insert(blocks[i].name, i);

    PatchedWorld out;
    QList<Edit> edits;
    const bool stage2 = threeValuePoses > fourValuePoses;
    QList<ModelPose> latest; // a model moved twice keeps its last pose
    for (qsizetype i = poses.size() - 1; i >= 0; --i)
        if (std::none_of(latest.begin(), latest.end(), [&](const ModelPose& m) { return m.name == poses[i].name; }))
            latest.prepend(poses[i]);
    for (const ModelPose& pose : latest) {
        const auto it = byName.constFind(pose.name);
        if (it == byName.constEnd()) {
            out.warnings << makeWarning(fileName, 0, 0,
                                        QStringLiteral("model '%1' is not a top-level block of this file (it may come from an include): "
                                                       "its new pose was not saved").arg(pose.name));
            continue;
        }
        const Block& b = blocks[*it];
        const QString x = formatNumber(pose.x, 3), y = formatNumber(pose.y, 3), a = formatNumber(pose.heading, 2);
        if (b.poseOpen >= 0) {
            QString tuple;
            if (b.poseValues.size() == 3)
                tuple = QStringLiteral("[ %1 %2 %3 ]").arg(x, y, a);
            else
                tuple = QStringLiteral("[ %1 %2 %3 %4 ]").arg(x, y, b.poseValues.size() >= 4 ? b.poseValues[2] : QStringLiteral("0"), a);
            edits << Edit{b.poseOpen, b.poseClose + 1, tuple};
        } else {
            const QString tuple = stage2 ? QStringLiteral(" pose [ %1 %2 %3 ]").arg(x, y, a) : QStringLiteral(" pose [ %1 %2 0 %3 ]").arg(x, y, a);
            edits << Edit{b.nameEnd, b.nameEnd, tuple};
        }
    }
    std::sort(edits.begin(), edits.end(), [](const Edit& l, const Edit& r) { return l.from > r.from; });
    out.text = text;
    for (const Edit& e : edits)
        out.text.replace(e.from, e.to - e.from, e.text);
    return out;
}

} // namespace bebal
