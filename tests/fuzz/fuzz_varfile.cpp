// libFuzzer target "varfile": `.var` files (core/formats/varfile).
#include "tests/fuzz/fuzzsupport.h"
#include "tests/fuzz/fuzztargets.h"

#include "core/formats/varfile.h"

namespace bebal::fuzz {

void feedVarFile(QByteArrayView input)
{
    const QString text = QString::fromUtf8(input);
    auto file = VarFile::parse(text, QStringLiteral("fuzz.var"));
    if (!file) {
        require(!file.error().isEmpty(), "a rejected .var has a diagnostic");
        return;
    }
    // SPEC §3: saving reproduces comments, blank lines and order; nothing was edited.
    require(file->toText() == text, "VarFile::toText() of an unedited file is its text");
    for (const VarFile::Line& line : file->lines()) {
        if (line.name.isEmpty())
            continue;
        require(line.line >= 1 && line.column >= 1, "a variable has a 1-based position");
        require(VarFile::parseNumber(VarFile::formatNumber(line.value)) == line.value, "a value's shortest text reads back");
    }
    // Editing a value rewrites only that line; the result must read back with the new value.
    if (!file->names().isEmpty()) {
        VarFile edited = *file;
        edited.setValue(file->names().first(), 0.25);
        auto again = VarFile::parse(edited.toText(), QStringLiteral("fuzz.var"));
        require(again.has_value() && again->value(file->names().first()) == 0.25, "an edited .var reads back");
    }
}

} // namespace bebal::fuzz

BEBAL_FUZZ_TARGET(bebal::fuzz::feedVarFile)
