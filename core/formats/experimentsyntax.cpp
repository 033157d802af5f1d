#include "core/formats/experimentsyntax.h"

#include "core/formats/textio.h"

namespace bebal::experimentsyntax {

namespace {

qsizetype skipSpace(QStringView t, qsizetype i)
{
    while (i < t.size() && t[i].isSpace())
        ++i;
    return i;
}

// A token ends at a space or where a comment starts.
qsizetype tokenEnd(QStringView t, qsizetype i)
{
    while (i < t.size() && !t[i].isSpace() && t[i] != u'#')
        ++i;
    return i;
}

} // namespace

QList<ExperimentLine> lines(QStringView text)
{
    QList<ExperimentLine> result;
    int number = 0;
    for (const TextLine& l : splitLines(text)) {
        ExperimentLine line;
        line.number = ++number;
        line.text = l.text.toString();
        line.newline = l.newline.toString();
        const QStringView t(line.text);
        const qsizetype keyStart = skipSpace(t, 0);
        if (keyStart < t.size() && t[keyStart] != u'#') {
            line.keyEnd = tokenEnd(t, keyStart);
            line.key = t.sliced(keyStart, line.keyEnd - keyStart).toString();
            line.keyColumn = static_cast<int>(keyStart) + 1;
        }
        result.append(std::move(line));
    }
    return result;
}

Diagnostics readValue(ExperimentLine& line, bool restOfLine, const QString& key, const QString& fileName)
{
    Diagnostics errors;
    const QStringView t(line.text);
    const qsizetype n = t.size();
    qsizetype i = skipSpace(t, line.keyEnd);
    if (restOfLine) {
        // An expression is the rest of the line: it contains spaces.
        qsizetype end = t.indexOf(u'#', i);
        if (end < 0)
            end = n;
        while (end > i && t[end - 1].isSpace())
            --end;
        line.valueStart = i;
        line.valueEnd = end;
        line.valueColumn = static_cast<int>(i) + 1;
        line.value = t.sliced(i, end - i).toString();
        return errors;
    }
    if (i < n && t[i] == u'"') {
        const qsizetype close = t.indexOf(u'"', i + 1);
        if (close < 0) {
            errors << makeError(fileName, line.number, static_cast<int>(i) + 1,
                                QStringLiteral("unterminated quoted value for %1 (add the closing '\"')").arg(key));
            return errors;
        }
        line.valueStart = i;
        line.valueEnd = close + 1;
        line.valueColumn = static_cast<int>(i) + 2;
        line.value = t.sliced(i + 1, close - i - 1).toString();
        i = close + 1;
    } else if (i < n && t[i] != u'#') {
        const qsizetype end = tokenEnd(t, i);
        line.valueStart = i;
        line.valueEnd = end;
        line.valueColumn = static_cast<int>(i) + 1;
        line.value = t.sliced(i, end - i).toString();
        i = end;
    }
    if (!line.value.isEmpty()) {
        i = skipSpace(t, i);
        if (i < n && t[i] != u'#') {
            const QStringView extra = t.sliced(i, tokenEnd(t, i) - i);
            errors << makeError(fileName, line.number, static_cast<int>(i) + 1,
                                QStringLiteral("unexpected '%1' after the value of %2 (quote values that contain spaces)")
                                    .arg(shownText(extra), key));
        }
    }
    return errors;
}

} // namespace bebal::experimentsyntax
