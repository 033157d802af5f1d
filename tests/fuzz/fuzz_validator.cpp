// libFuzzer target "validator": symbol resolution of a behaviours document
// (core/control/validator) against Registry::createDefault() and a `.var`. The input is the
// XML, then optionally `#%file NAME.var` and the variables.
#include "tests/fuzz/fuzzsupport.h"
#include "tests/fuzz/fuzztargets.h"

#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/control/validator.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/varfile.h"

namespace bebal::fuzz {

void feedValidator(QByteArrayView input)
{
    static const std::shared_ptr<const Registry> registry = Registry::createDefault();
    const QList<InputFile> files = splitFiles(input);
    auto doc = BehaviourDocument::parse(QString::fromUtf8(files.first().data), QStringLiteral("fuzz.xml"));
    if (!doc)
        return;
    std::optional<VarFile> vars;
    if (files.size() > 1) {
        auto parsed = VarFile::parse(QString::fromUtf8(files[1].data), QStringLiteral("fuzz.var"));
        if (parsed)
            vars = std::move(*parsed);
    }
    const VarFile* varsPointer = vars ? &*vars : nullptr;
    Validator::Options withZones;
    withZones.zones = QStringList{QStringLiteral("HOME"), QStringLiteral("NEST")};
    withZones.zonesKnown = true;
    for (const Validator& validator : {Validator(registry), Validator(registry, withZones)}) {
        const Diagnostics diagnostics = validator.check(*doc, varsPointer);
        Diagnostics warnings;
        auto program = validator.compile(*doc, varsPointer, &warnings);
        require(program.has_value() == !hasErrors(diagnostics), "compile() succeeds exactly when check() finds no error");
        for (const Diagnostic& d : program ? warnings : program.error())
            require(d.file == QStringLiteral("fuzz.xml") || d.file == QStringLiteral("fuzz.var"),
                    "a diagnostic names the document or the variables");
    }
}

} // namespace bebal::fuzz

BEBAL_FUZZ_TARGET(bebal::fuzz::feedValidator)
