#include "core/formats/worldposepatcher.h"

#include "core/formats/worldfile.h"

#include <QHash>
#include <algorithm>
#include <cmath>

namespace bebal {

namespace {

/// One top-level model block as the patcher sees it.
struct Block {
    QString name;
    bool inheritedName = false;  ///< the name comes from the block's define, not the block
    int typeLine = 0;            ///< of the type word, as WorldFile reports the entity
    int typeColumn = 0;
    qsizetype open = -1;         ///< offset of the block's '('
    qsizetype nameEnd = -1;      ///< offset just after the name's closing quote
    qsizetype poseOpen = -1;     ///< offset of the pose tuple's '['
    qsizetype poseClose = -1;    ///< offset of its ']'
    QStringList poseValues;      ///< values as written
    QString inheritedZ;          ///< the z of a pose the block inherits (Stage 3/4), else empty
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

std::expected<PatchedWorld, Diagnostics> WorldPosePatcher::patch(const QString& text, const QString& fileName, const QList<ModelPose>& poses,
                                                                  const WorldFile::IncludeResolver& resolver)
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
                if (!inDefine) {
                    Block b;
                    b.open = offsetOf(t);
                    if (i >= 1 && tk[i - 1].kind == K::Word) {
                        b.typeLine = tk[i - 1].line;
                        b.typeColumn = tk[i - 1].column;
                    }
                    blocks.append(b);
                }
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

    // Names inherited from defines, and models written in included files: only the resolved
    // world knows them. A world that does not load (a missing include) keeps the names written here.
    QHash<QString, QString> includedModels; ///< name → the included file its block is written in
    if (!poses.isEmpty()) {
        if (auto world = WorldFile::parse(text, fileName, resolver)) {
            for (const WorldEntity& e : world->root().children) {
                if (e.name.isEmpty())
                    continue;
                if (e.file != fileName) {
                    if (!includedModels.contains(e.name))
                        includedModels.insert(e.name, e.file);
                    continue;
                }
                for (Block& b : blocks) {
                    if (b.typeLine != e.line || b.typeColumn != e.column)
                        continue;
                    if (b.name.isEmpty()) {
                        b.name = e.name;
                        b.inheritedName = true;
                    }
                    if (const WorldProperty* pose = e.property(QStringLiteral("pose")); pose && pose->values.size() >= 4)
                        b.inheritedZ = pose->values[2].text;
                }
            }
        }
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
            if (const auto inc = includedModels.constFind(pose.name); inc != includedModels.constEnd()) {
                out.warnings << makeWarning(fileName, 0, 0,
                                            QStringLiteral("model '%1' is written in the included file '%2', which the studio does not "
                                                           "edit: its new pose was not saved (instantiate it in this file, e.g. "
                                                           "from a define in '%2', to save its pose here)").arg(pose.name, *inc));
                continue;
            }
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
            // A pose inherited from a define keeps its z; a new one follows the file's habit.
            const QString z = b.inheritedZ.isEmpty() ? QStringLiteral("0") : b.inheritedZ;
            const QString tuple = stage2 && b.inheritedZ.isEmpty() ? QStringLiteral(" pose [ %1 %2 %3 ]").arg(x, y, a)
                                                                   : QStringLiteral(" pose [ %1 %2 %3 %4 ]").arg(x, y, z, a);
            // After its own name, or right after the '(' of an instantiation that inherits its name.
            const qsizetype at = b.inheritedName ? b.open + 1 : b.nameEnd;
            const bool spaced = !b.inheritedName || (at < text.size() && text[at].isSpace());
            edits << Edit{at, at, spaced ? tuple : tuple + u' '};
        }
    }
    std::sort(edits.begin(), edits.end(), [](const Edit& l, const Edit& r) { return l.from > r.from; });
    out.text = text;
    for (const Edit& e : edits)
        out.text.replace(e.from, e.to - e.from, e.text);
    return out;
}

} // namespace bebal
