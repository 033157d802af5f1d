// libFuzzer target "behaviours": behaviours XML files (core/formats/behaviourdocument).
#include "tests/fuzz/fuzzsupport.h"
#include "tests/fuzz/fuzztargets.h"

#include "core/formats/behaviourdocument.h"

namespace bebal::fuzz {

void feedBehaviours(QByteArrayView input)
{
    // load() is what every command uses: it detects the encoding from the bytes.
    const QString path = writeScratch(QStringLiteral("fuzz.xml"), input);
    auto doc = BehaviourDocument::load(path);
    if (!doc) {
        require(!doc.error().isEmpty(), "a rejected document has a diagnostic");
        return;
    }
    // The canonical form the editor saves must read back as the same document.
    const QString xml = doc->toXml();
    auto again = BehaviourDocument::parse(xml, QStringLiteral("canonical.xml"));
    require(again.has_value(), "the canonical XML of an accepted document parses");
    require(*again == *doc, "the canonical XML reads back as the same document");
    for (const BehaviourDecl& b : doc->behaviours)
        (void)doc->indexOf(b.name);
}

} // namespace bebal::fuzz

BEBAL_FUZZ_TARGET(bebal::fuzz::feedBehaviours)
