<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="sk_SK">
<context>
    <name>BehaviourEdits</name>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="55"/>
        <source>%1 cannot be empty</source>
        <translation>chýba %1</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="64"/>
        <source>&apos;%1&apos; contains a character that XML cannot store (U+%2); remove it</source>
        <translation>&apos;%1&apos; obsahuje znak, ktorý XML nedokáže uložiť (U+%2); odstráňte ho</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="98"/>
        <source>select a behaviour to add the condition to</source>
        <translation>vyberte správanie, ku ktorému sa má podmienka pridať</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="101"/>
        <source>unknown sensor &apos;%1&apos;%2</source>
        <translation>neznámy senzor &apos;%1&apos;%2</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="114"/>
        <source>select a behaviour to add the call to</source>
        <translation>vyberte správanie, ku ktorému sa má volanie pridať</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="120"/>
        <source>unknown behaviour &apos;%1&apos;%2</source>
        <translation>neznáme správanie &apos;%1&apos;%2</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="134"/>
        <source>select a condition or a call to add a value to</source>
        <translation>vyberte podmienku alebo volanie, ku ktorému sa má hodnota pridať</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="177"/>
        <source>a value</source>
        <translation>hodnota</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="224"/>
        <source>Duplicate behaviour &apos;%1&apos;</source>
        <translation>Duplikovať správanie &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="229"/>
        <source>Duplicate condition &apos;%1&apos;</source>
        <translation>Duplikovať podmienku &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="235"/>
        <source>Duplicate call &apos;%1&apos;</source>
        <translation>Duplikovať volanie &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="242"/>
        <source>Duplicate constraint &apos;%1&apos;</source>
        <translation>Duplikovať obmedzenie &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="252"/>
        <source>Duplicate argument &apos;%1&apos;</source>
        <translation>Duplikovať argument &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="286"/>
        <source>select a constraint, an argument, a condition or a call to put &apos;%1&apos; in</source>
        <translation>vyberte obmedzenie, argument, podmienku alebo volanie, kam sa má &apos;%1&apos; vložiť</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="324"/>
        <source>Rename behaviour &apos;%1&apos; to &apos;%2&apos;</source>
        <translation>Premenovať správanie &apos;%1&apos; na &apos;%2&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="341"/>
        <source>a behaviour name</source>
        <translation>názov správania</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="344"/>
        <source>a sensor name</source>
        <translation>názov senzora</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="347"/>
        <source>the called behaviour</source>
        <translation>volané správanie</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="350"/>
        <source>a value (a number, a variable or a constant)</source>
        <translation>hodnota (číslo, premenná alebo konštanta)</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="396"/>
        <source>a type</source>
        <translation>typ</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="414"/>
        <source>a weight is a number of at least 0 or a variable name, not &apos;%1&apos;</source>
        <translation>váha je číslo najmenej 0 alebo názov premennej, nie &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>ControllerTexts</name>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="12"/>
        <source>Wander and avoid</source>
        <translation>Blúdenie a vyhýbanie sa</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="14"/>
        <source>Empty</source>
        <translation>Prázdny</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="21"/>
        <source>One behaviour, drive, that moves with VAR_SPEED and VAR_TURN. Both are 0, so the robots stand still until you change them or add behaviours above it.</source>
        <translation>Jedno správanie, drive, ktoré sa pohybuje rýchlosťou VAR_SPEED a otáča rýchlosťou VAR_TURN. Obe sú 0, takže roboty stoja, kým ich nezmeníte alebo nad neho nepridáte ďalšie správania.</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="27"/>
        <source>Drives straight on and turns away from obstacles in front and to either side, seen with the laser.</source>
        <translation>Ide rovno a odbočí od prekážok vpredu a po oboch stranách, ktoré vidí laserom.</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="29"/>
        <source>Drives straight on and turns away from obstacles in front and to either side, seen with the sonar ring.</source>
        <translation>Ide rovno a odbočí od prekážok vpredu a po oboch stranách, ktoré vidí prstencom sonarov.</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="30"/>
        <source>These robots share no sonar or laser, so they cannot see obstacles: they drive in wide circles and back off turning when their motor stalls.</source>
        <translation>Tieto roboty nemajú spoločný sonar ani laser, takže prekážky nevidia: jazdia v širokých kruhoch a keď sa im zablokuje motor, cúvnu s otočením.</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="38"/>
        <source>sonar</source>
        <translation>sonar</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="40"/>
        <source>laser</source>
        <translation>laser</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="42"/>
        <source>camera</source>
        <translation>kamera</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="44"/>
        <source>gripper</source>
        <translation>chápadlo</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="45"/>
        <source>no sensors</source>
        <translation>bez senzorov</translation>
    </message>
</context>
<context>
    <name>EditCommandText</name>
    <message>
        <location filename="../widgets/editcommands.cpp" line="22"/>
        <source>Add behaviour &apos;%1&apos;</source>
        <translation>Pridať správanie &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="40"/>
        <source>Remove behaviour &apos;%1&apos;</source>
        <translation>Odstrániť správanie &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="58"/>
        <source>Raise priority of &apos;%1&apos;</source>
        <translation>Zvýšiť prioritu &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="58"/>
        <source>Lower priority of &apos;%1&apos;</source>
        <translation>Znížiť prioritu &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="77"/>
        <source>Add condition &apos;%1&apos;</source>
        <translation>Pridať podmienku &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="96"/>
        <source>Remove condition &apos;%1&apos;</source>
        <translation>Odstrániť podmienku &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="113"/>
        <source>Add constraint &apos;%1&apos;</source>
        <translation>Pridať obmedzenie &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="129"/>
        <source>Remove constraint &apos;%1&apos;</source>
        <translation>Odstrániť obmedzenie &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="148"/>
        <source>Add call &apos;%1&apos;</source>
        <translation>Pridať volanie &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="167"/>
        <source>Remove call &apos;%1&apos;</source>
        <translation>Odstrániť volanie &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="184"/>
        <source>Add argument &apos;%1&apos;</source>
        <translation>Pridať argument &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="200"/>
        <source>Remove argument &apos;%1&apos;</source>
        <translation>Odstrániť argument &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="219"/>
        <source>Set value &apos;%1&apos;</source>
        <translation>Nastaviť hodnotu &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="240"/>
        <source>Rename behaviour to &apos;%1&apos;</source>
        <translation>Premenovať správanie na &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="243"/>
        <source>Make behaviour &apos;%1&apos; a procedure</source>
        <translation>Zmeniť správanie &apos;%1&apos; na procedúru</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="244"/>
        <source>Set type of &apos;%1&apos; to &apos;%2&apos;</source>
        <translation>Nastaviť typ &apos;%1&apos; na &apos;%2&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="248"/>
        <source>Set sensor to &apos;%1&apos;</source>
        <translation>Nastaviť senzor na &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="251"/>
        <source>Call &apos;%1&apos;</source>
        <translation>Volať &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="254"/>
        <source>Negate condition</source>
        <translation>Negovať podmienku</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="254"/>
        <source>Remove negation</source>
        <translation>Odstrániť negáciu</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="257"/>
        <source>Set weight of &apos;%1&apos; to %2</source>
        <translation>Nastaviť váhu &apos;%1&apos; na %2</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="278"/>
        <source>Edit XML</source>
        <translation>Upraviť XML</translation>
    </message>
</context>
<context>
    <name>ItemText</name>
    <message>
        <location filename="../widgets/itemtext.cpp" line="56"/>
        <source>not %1</source>
        <translation>nie %1</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="76"/>
        <source>custom procedure</source>
        <translation>vlastná procedúra</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="76"/>
        <source>procedure</source>
        <translation>procedúra</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="86"/>
        <source>custom, priority %1</source>
        <translation>vlastné, priorita %1</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="86"/>
        <source>priority %1</source>
        <translation>priorita %1</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="89"/>
        <source>negated condition</source>
        <translation>negovaná podmienka</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="89"/>
        <source>condition</source>
        <translation>podmienka</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="91"/>
        <source>call</source>
        <translation>volanie</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="97"/>
        <source>constraint %1</source>
        <translation>obmedzenie %1</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="98"/>
        <source>argument %1</source>
        <translation>argument %1</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="111"/>
        <source>fires when all its conditions hold and no behaviour above it fires</source>
        <translation>spustí sa, keď platia všetky jeho podmienky a nespustí sa žiadne správanie nad ním</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="112"/>
        <source>a procedure: runs its calls when another behaviour calls it</source>
        <translation>procedúra: vykoná svoje volania, keď ju zavolá iné správanie</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="120"/>
        <source>runs the behaviour &apos;%1&apos; of this document</source>
        <translation>spustí správanie &apos;%1&apos; tohto dokumentu</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="45"/>
        <location filename="../widgets/itemtext.cpp" line="130"/>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="79"/>
        <source>custom, weight %1</source>
        <translation>vlastné, váha %1</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="79"/>
        <source>weight %1</source>
        <translation>váha %1</translation>
    </message>
</context>
<context>
    <name>ProjectCopy</name>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="77"/>
        <location filename="../app/studio/projectcopy.cpp" line="80"/>
        <source>cannot read &apos;%1&apos;: %2</source>
        <translation>nedá sa čítať &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="152"/>
        <source>cannot write &apos;%1&apos;: a folder of that name is in the way</source>
        <translation>nedá sa zapísať &apos;%1&apos;: prekáža priečinok s týmto názvom</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="165"/>
        <source>cannot write &apos;%1&apos;: cannot create the folder &apos;%2&apos;</source>
        <translation>nedá sa zapísať &apos;%1&apos;: priečinok &apos;%2&apos; sa nedá vytvoriť</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="181"/>
        <source>cannot write &apos;%1&apos;: it cannot be replaced</source>
        <translation>nedá sa zapísať &apos;%1&apos;: súbor sa nedá nahradiť</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="187"/>
        <source>cannot write &apos;%1&apos;: the new file cannot be moved into place</source>
        <translation>nedá sa zapísať &apos;%1&apos;: nový súbor sa nedá presunúť na miesto</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="201"/>
        <source>cannot copy the world: %1</source>
        <translation>svet sa nedá skopírovať: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="216"/>
        <source>&apos;%1&apos; and &apos;%2&apos; would both be copied to &apos;%3&apos;</source>
        <translation>&apos;%1&apos; aj &apos;%2&apos; by sa skopírovali do &apos;%3&apos;</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="249"/>
        <source>&apos;%1&apos; names &apos;%2&apos;, which does not exist</source>
        <translation>&apos;%1&apos; odkazuje na &apos;%2&apos;, ktorý neexistuje</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="75"/>
        <source>Bebal projects (*.exp *.xml *.var *.world *.cfg);;Experiments (*.exp);;Behaviours (*.xml);;Variables (*.var);;Stage worlds (*.world);;Player configs (*.cfg);;All files (*)</source>
        <translation>Projekty Bebal (*.exp *.xml *.var *.world *.cfg);;Experimenty (*.exp);;Správania (*.xml);;Premenné (*.var);;Svety Stage (*.world);;Konfigurácie Player (*.cfg);;Všetky súbory (*)</translation>
    </message>
</context>
<context>
    <name>VariableCommandText</name>
    <message>
        <location filename="../widgets/variablecommands.cpp" line="22"/>
        <source>Set %1 to %2</source>
        <translation>Nastaviť %1 na %2</translation>
    </message>
    <message>
        <location filename="../widgets/variablecommands.cpp" line="39"/>
        <source>Make %1 a gene</source>
        <translation>Urobiť z %1 gén</translation>
    </message>
    <message>
        <location filename="../widgets/variablecommands.cpp" line="39"/>
        <source>Make %1 no gene</source>
        <translation>Zrušiť gén %1</translation>
    </message>
    <message>
        <location filename="../widgets/variablecommands.cpp" line="56"/>
        <source>Set range of %1 to [%2, %3]</source>
        <translation>Nastaviť rozsah %1 na [%2, %3]</translation>
    </message>
</context>
<context>
    <name>bebal::Autosave</name>
    <message>
        <location filename="../app/studio/autosave.cpp" line="79"/>
        <source>autosave failed: %1</source>
        <translation>automatické ukladanie zlyhalo: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="109"/>
        <source>Recover Unsaved Changes</source>
        <translation>Obnoviť neuložené zmeny</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="110"/>
        <source>Bebal Studio did not close cleanly. Restore the unsaved changes to %1?</source>
        <translation>Bebal Studio sa neukončilo správne. Obnoviť neuložené zmeny v %1?</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="114"/>
        <source>behaviours</source>
        <translation>správania</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="116"/>
        <source>variables</source>
        <translation>premenné</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="118"/>
        <source>experiment settings</source>
        <translation>nastavenia experimentu</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/autosave.cpp" line="120"/>
        <source>poses of %n body(s)</source>
        <translation>
            <numerusform>polohy %n telesa</numerusform>
            <numerusform>polohy %n telies</numerusform>
            <numerusform>polohy %n telies</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="121"/>
        <source>Autosaved %1: %2.</source>
        <translation>Automaticky uložené %1: %2.</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="123"/>
        <source>Restore</source>
        <translation>Obnoviť</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="124"/>
        <source>Discard</source>
        <translation>Zahodiť</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="125"/>
        <source>Not Now</source>
        <translation>Teraz nie</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="145"/>
        <source>discarded the autosaved changes of %1: its files were saved after them</source>
        <translation>automaticky uložené zmeny %1 boli zahodené: jeho súbory boli uložené neskôr</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="153"/>
        <source>discarded the autosaved changes of %1</source>
        <translation>automaticky uložené zmeny %1 boli zahodené</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="157"/>
        <source>kept the autosaved changes of %1 in %2; autosave is off for it until they are restored (open the project again) or discarded</source>
        <translation>automaticky uložené zmeny %1 zostali v %2; automatické ukladanie je preň vypnuté, kým ich neobnovíte (otvorte projekt znova) alebo nezahodíte</translation>
    </message>
</context>
<context>
    <name>bebal::BehaviourEditor</name>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="34"/>
        <source>Behaviour editing</source>
        <translation>Úpravy správaní</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="53"/>
        <source>Filter palette…</source>
        <translation>Filtrovať paletu…</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="62"/>
        <source>Location</source>
        <translation>Miesto</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="62"/>
        <source>Message</source>
        <translation>Správa</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="86"/>
        <source>Tree</source>
        <translation>Strom</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="87"/>
        <source>XML</source>
        <translation>XML</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="157"/>
        <source>Add Behaviour</source>
        <translation>Pridať správanie</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="157"/>
        <source>Add a behaviour after the selected one</source>
        <translation>Pridať správanie za vybrané</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="158"/>
        <source>Add Value</source>
        <translation>Pridať hodnotu</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="158"/>
        <source>Add a constraint or an argument to the selected condition or call</source>
        <translation>Pridať obmedzenie alebo argument k vybranej podmienke alebo volaniu</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="159"/>
        <source>Duplicate</source>
        <translation>Duplikovať</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="159"/>
        <source>Copy the selected item</source>
        <translation>Skopírovať vybranú položku</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="160"/>
        <source>Remove</source>
        <translation>Odstrániť</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="160"/>
        <source>Remove the selected item and everything under it</source>
        <translation>Odstrániť vybranú položku aj všetko pod ňou</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="161"/>
        <source>Raise Priority</source>
        <translation>Zvýšiť prioritu</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="161"/>
        <source>Move the selected behaviour up: it is tried earlier</source>
        <translation>Posunúť vybrané správanie vyššie: skúša sa skôr</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="162"/>
        <source>Lower Priority</source>
        <translation>Znížiť prioritu</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="162"/>
        <source>Move the selected behaviour down: it is tried later</source>
        <translation>Posunúť vybrané správanie nižšie: skúša sa neskôr</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="163"/>
        <source>Negate</source>
        <translation>Negovať</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="163"/>
        <source>The condition holds when the sensor test fails</source>
        <translation>Podmienka platí, keď test senzora zlyhá</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="164"/>
        <source>Custom</source>
        <translation>Vlastné</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="164"/>
        <source>The behaviour&apos;s action is the registered C++ behaviour of that name</source>
        <translation>Akciou správania je registrované správanie v C++ s týmto názvom</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="167"/>
        <source>Ctrl+D</source>
        <translation>Ctrl+D</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="169"/>
        <source>Ctrl+Up</source>
        <translation>Ctrl+Up</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="170"/>
        <source>Ctrl+Down</source>
        <translation>Ctrl+Down</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="186"/>
        <source>Add Condition</source>
        <translation>Pridať podmienku</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="187"/>
        <source>Add a condition on a sensor to the selected behaviour</source>
        <translation>Pridať k vybranému správaniu podmienku na senzor</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="191"/>
        <source>Add Call</source>
        <translation>Pridať volanie</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="192"/>
        <source>Add a call of a behaviour to the selected behaviour</source>
        <translation>Pridať k vybranému správaniu volanie správania</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="248"/>
        <source>a candidate behaviour of this document</source>
        <translation>kandidátske správanie tohto dokumentu</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="248"/>
        <source>a procedure of this document</source>
        <translation>procedúra tohto dokumentu</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="68"/>
        <source>priority</source>
        <translation>priorita</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="69"/>
        <source>blend</source>
        <translation>miešanie</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="70"/>
        <source>How the behaviours whose conditions hold are arbitrated: priority (the first one fires) or blend (each adds its weighted move)</source>
        <translation>Ako sa rozhoduje medzi správaniami, ktorých podmienky platia: priorita (vykoná sa prvé) alebo miešanie (každé pridá svoj vážený pohyb)</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="75"/>
        <source>Arbiter:</source>
        <translation>Rozhodca:</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="386"/>
        <source>Switch arbiter to %1</source>
        <translation>Prepnúť rozhodcu na %1</translation>
    </message>
</context>
<context>
    <name>bebal::BehaviourPalette</name>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="99"/>
        <source>Sensors</source>
        <translation>Senzory</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="113"/>
        <source>Constants</source>
        <translation>Konštanty</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="122"/>
        <source>Variables</source>
        <translation>Premenné</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="125"/>
        <source>value %1</source>
        <translation>hodnota %1</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="127"/>
        <source>Behaviours</source>
        <translation>Správania</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="128"/>
        <source>Built-in</source>
        <translation>Vstavané</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="129"/>
        <source>Custom</source>
        <translation>Vlastné</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="130"/>
        <source>This document</source>
        <translation>Tento dokument</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="143"/>
        <source>a candidate behaviour of this document</source>
        <translation>kandidátske správanie tohto dokumentu</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="143"/>
        <source>a procedure of this document</source>
        <translation>procedúra tohto dokumentu</translation>
    </message>
</context>
<context>
    <name>bebal::BehaviourTreeModel</name>
    <message>
        <location filename="../widgets/behaviourtreemodel.cpp" line="665"/>
        <source>warning: %1</source>
        <translation>varovanie: %1</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourtreemodel.cpp" line="724"/>
        <source>Element</source>
        <translation>Prvok</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourtreemodel.cpp" line="726"/>
        <source>Detail</source>
        <translation>Detail</translation>
    </message>
</context>
<context>
    <name>bebal::BreakpointPanel</name>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="25"/>
        <source>Behaviour fires</source>
        <translation>Správanie sa spustí</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="25"/>
        <source>Conditions hold</source>
        <translation>Podmienky platia</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="25"/>
        <source>Expression holds</source>
        <translation>Výraz platí</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="26"/>
        <source>Fires: the behaviour takes control of the robot. Conditions hold: the arbiter finds the behaviour&apos;s conditions true after finding them false. Expression: FITNESS syntax over the trial&apos;s metrics and the variables becomes true. Each stops the trial once, in the first cycle it becomes true.</source>
        <translation>Spustí sa: správanie prevezme riadenie robota. Podmienky platia: arbiter zistí, že podmienky správania platia, potom čo neplatili. Výraz: výraz v syntaxi FITNESS nad metrikami pokusu a premennými začne platiť. Každý zastaví pokus raz, v prvom cykle, v ktorom začne platiť.</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="30"/>
        <source>The behaviour to watch</source>
        <translation>Sledované správanie</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="32"/>
        <source>The robot to watch, or any robot</source>
        <translation>Sledovaný robot alebo ktorýkoľvek robot</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="34"/>
        <source>e.g. NR_OF_BLOCKS_DROPPED &gt;= 3</source>
        <translation>napr. NR_OF_BLOCKS_DROPPED &gt;= 3</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="35"/>
        <source>Metrics: MAXIMAL_RUNTIME, ACTUAL_RUNTIME, SIM_TIME, NR_OF_ROBOTS, NR_OF_BLOCKS_DROPPED, BLOCKS_HELD, DISTANCE_TRAVELLED, COLLISIONS, GRIPPER_HOLDING, and the variables</source>
        <translation>Metriky: MAXIMAL_RUNTIME, ACTUAL_RUNTIME, SIM_TIME, NR_OF_ROBOTS, NR_OF_BLOCKS_DROPPED, BLOCKS_HELD, DISTANCE_TRAVELLED, COLLISIONS, GRIPPER_HOLDING a premenné</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="37"/>
        <source>Add</source>
        <translation>Pridať</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="38"/>
        <source>Add the breakpoint</source>
        <translation>Pridať bod prerušenia</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="52"/>
        <source>Untick a breakpoint to keep it without stopping at it</source>
        <translation>Odškrtnutý bod prerušenia zostane v zozname, ale nezastaví</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="57"/>
        <source>Remove</source>
        <translation>Odstrániť</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="58"/>
        <source>Remove the selected breakpoint</source>
        <translation>Odstrániť vybraný bod prerušenia</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="95"/>
        <location filename="../widgets/breakpointpanel.cpp" line="219"/>
        <source>any robot</source>
        <translation>ktorýkoľvek robot</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="139"/>
        <source>open a project first</source>
        <translation>najprv otvorte projekt</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="143"/>
        <source>column %1: %2</source>
        <translation>stĺpec %1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="173"/>
        <source>write an expression, e.g. COLLISIONS &gt; 0</source>
        <translation>napíšte výraz, napr. COLLISIONS &gt; 0</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="175"/>
        <source>the behaviours have no candidate (a behaviour with conditions) to watch</source>
        <translation>správania nemajú kandidáta (správanie s podmienkami), ktorého by bolo možné sledovať</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="227"/>
        <source>%1 fires (%2)</source>
        <translation>%1 sa spustí (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="230"/>
        <source>the conditions of %1 hold (%2)</source>
        <translation>podmienky %1 platia (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="233"/>
        <source>%1 becomes true</source>
        <translation>%1 začne platiť</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="240"/>
        <source> — never stops: %1</source>
        <translation> — nikdy nezastaví: %1</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="242"/>
        <source> — never stops: the behaviours have no &apos;%1&apos;</source>
        <translation> — nikdy nezastaví: správania nemajú &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="269"/>
        <source>Stopped at %1 s (cycle %2, %3): %4</source>
        <translation>Zastavené v čase %1 s (cyklus %2, %3): %4</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="270"/>
        <source>Stopped at %1 s (cycle %2): %3</source>
        <translation>Zastavené v čase %1 s (cyklus %2): %3</translation>
    </message>
</context>
<context>
    <name>bebal::ChartExport</name>
    <message>
        <location filename="../widgets/chartexport.cpp" line="54"/>
        <source>cannot draw the chart as SVG for &apos;%1&apos;</source>
        <translation>graf sa nedá vykresliť ako SVG pre &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/chartexport.cpp" line="64"/>
        <source>cannot encode the chart as PNG for &apos;%1&apos;</source>
        <translation>graf sa nedá zakódovať ako PNG pre &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>bebal::ComparisonChart</name>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="77"/>
        <source>generation</source>
        <translation>generácia</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="80"/>
        <source>fitness</source>
        <translation>fitness</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="94"/>
        <source>%1: no such folder (choose run folders, e.g. log/construction-4/run_0001, their LOG_FOLDER, or a sweep folder)</source>
        <translation>%1: taký priečinok neexistuje (vyberte priečinky behov, napr. log/construction-4/run_0001, ich LOG_FOLDER alebo priečinok príkazu sweep)</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="110"/>
        <source>%1 holds no run (no results.csv in it or in the folders below it): choose a run folder, its LOG_FOLDER or a sweep folder</source>
        <translation>%1 neobsahuje žiadny beh (nie je v ňom ani v priečinkoch pod ním žiadny results.csv): vyberte priečinok behu, jeho LOG_FOLDER alebo priečinok príkazu sweep</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="178"/>
        <source>no runs: add run folders</source>
        <translation>žiadne behy: pridajte priečinky behov</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/comparisonchart.cpp" line="179"/>
        <source>%n run(s)</source>
        <translation>
            <numerusform>%n beh</numerusform>
            <numerusform>%n behy</numerusform>
            <numerusform>%n behov</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="210"/>
        <location filename="../widgets/comparisonchart.cpp" line="216"/>
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="210"/>
        <location filename="../widgets/comparisonchart.cpp" line="216"/>
        <source>avg</source>
        <translation>priemer</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="210"/>
        <location filename="../widgets/comparisonchart.cpp" line="216"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/comparisonchart.cpp" line="211"/>
        <source>%1 fitness per generation, %n run(s) overlaid</source>
        <translation>
            <numerusform>%1 fitness podľa generácií, %n prekrytý beh</numerusform>
            <numerusform>%1 fitness podľa generácií, %n prekryté behy</numerusform>
            <numerusform>%1 fitness podľa generácií, %n prekrytých behov</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="221"/>
        <source>%1 mean</source>
        <translation>%1, priemer</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="241"/>
        <source>%1 ± sd</source>
        <translation>%1 ± sd</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="253"/>
        <source>linear trend</source>
        <translation>lineárny trend</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/comparisonchart.cpp" line="263"/>
        <source>Fitness per generation over %n run(s): mean ± sd</source>
        <translation>
            <numerusform>Fitness podľa generácií z %n behu: priemer ± sd</numerusform>
            <numerusform>Fitness podľa generácií z %n behov: priemer ± sd</numerusform>
            <numerusform>Fitness podľa generácií z %n behov: priemer ± sd</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="273"/>
        <source>Compare runs: add run folders</source>
        <translation>Porovnanie behov: pridajte priečinky behov</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="284"/>
        <source>No bands: %1</source>
        <translation>Žiadne pásma: %1</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="330"/>
        <source>Fitness of several GA runs compared (Bebal Studio)</source>
        <translation>Porovnanie fitness viacerých behov GA (Bebal Studio)</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="335"/>
        <source>cannot export the bands: %1</source>
        <translation>pásma sa nedajú exportovať: %1</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="339"/>
        <source>no runs to export: add run folders</source>
        <translation>nie sú žiadne behy na export: pridajte priečinky behov</translation>
    </message>
</context>
<context>
    <name>bebal::ComparisonDialog</name>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="22"/>
        <source>Trends</source>
        <translation>Trendy</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="25"/>
        <source>Compare Runs</source>
        <translation>Porovnať behy</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="29"/>
        <source>Mean ± sd over the runs</source>
        <translation>Priemer ± sd cez behy</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="30"/>
        <source>Overlay the runs</source>
        <translation>Prekryť behy</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="32"/>
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="32"/>
        <source>avg</source>
        <translation>priemer</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="32"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="35"/>
        <source>The line each run shows when overlaid</source>
        <translation>Čiara, ktorú každý beh zobrazí pri prekrytí</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="42"/>
        <source>Add Folders…</source>
        <translation>Pridať priečinky…</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="44"/>
        <source>A run folder (LOG_FOLDER/run_NNNN), a LOG_FOLDER with its runs, or a sweep folder</source>
        <translation>Priečinok behu (LOG_FOLDER/run_NNNN), LOG_FOLDER s jeho behmi alebo priečinok príkazu sweep</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="45"/>
        <source>Remove</source>
        <translation>Odstrániť</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="46"/>
        <source>Export…</source>
        <translation>Exportovať…</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="48"/>
        <source>Save the chart as PNG or SVG, or its numbers as CSV</source>
        <translation>Uložiť graf ako PNG alebo SVG, alebo jeho čísla ako CSV</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/comparisondialog.cpp" line="106"/>
        <source>%n run(s) added from %1</source>
        <translation>
            <numerusform>%n beh pridaný z %1</numerusform>
            <numerusform>%n behy pridané z %1</numerusform>
            <numerusform>%n behov pridaných z %1</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="119"/>
        <source>Add Run Folders</source>
        <translation>Pridať priečinky behov</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="126"/>
        <source>PNG images (*.png)</source>
        <translation>Obrázky PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="127"/>
        <source>Export Comparison</source>
        <translation>Exportovať porovnanie</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="128"/>
        <source>PNG images (*.png);;SVG drawings (*.svg);;CSV tables (*.csv)</source>
        <translation>Obrázky PNG (*.png);;Kresby SVG (*.svg);;Tabuľky CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="137"/>
        <source>exported to %1</source>
        <translation>exportované do %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/comparisondialog.cpp" line="145"/>
        <source>%1: %n generation(s)</source>
        <translation>
            <numerusform>%1: %n generácia</numerusform>
            <numerusform>%1: %n generácie</numerusform>
            <numerusform>%1: %n generácií</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>bebal::DocumentController</name>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="98"/>
        <source>a new controller for %1</source>
        <translation>nový riadiaci systém pre %1</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="100"/>
        <source>behaviours (%1)</source>
        <translation>správania (%1)</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="102"/>
        <source>variables (%1)</source>
        <translation>premenné (%1)</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="102"/>
        <source>new .var file</source>
        <translation>nový súbor .var</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="104"/>
        <source>experiment (%1)</source>
        <translation>experiment (%1)</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="110"/>
        <source>poses of %1 in %2</source>
        <translation>polohy %1 v %2</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="113"/>
        <source>edits</source>
        <translation>úpravy</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="123"/>
        <source>%1 (new controller)</source>
        <translation>%1 (nový riadiaci systém)</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="179"/>
        <source>Unsaved changes</source>
        <translation>Neuložené zmeny</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="179"/>
        <source>Save the changes to this project?</source>
        <translation>Uložiť zmeny v tomto projekte?</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="181"/>
        <source>Not saved yet: %1.</source>
        <translation>Zatiaľ neuložené: %1.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/documentcontroller.cpp" line="228"/>
        <source>this folder holds %n experiment(s) (%1): %2 is open; double-click another in the Project dock to switch</source>
        <translation>
            <numerusform>tento priečinok obsahuje %n experiment (%1): otvorený je %2; na prepnutie dvakrát kliknite na iný v paneli Projekt</numerusform>
            <numerusform>tento priečinok obsahuje %n experimenty (%1): otvorený je %2; na prepnutie dvakrát kliknite na iný v paneli Projekt</numerusform>
            <numerusform>tento priečinok obsahuje %n experimentov (%1): otvorený je %2; na prepnutie dvakrát kliknite na iný v paneli Projekt</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="268"/>
        <source>a new controller from the template &apos;%1&apos; for %2: save it to write its .xml, .var and .exp</source>
        <translation>nový riadiaci systém zo šablóny &apos;%1&apos; pre %2: uložením sa zapíšu jeho súbory .xml, .var a .exp</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="270"/>
        <source>every robot</source>
        <translation>všetky roboty</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="379"/>
        <location filename="../app/studio/documentcontroller.cpp" line="504"/>
        <source>cannot read &apos;%1&apos;: %2</source>
        <translation>nedá sa prečítať &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="387"/>
        <location filename="../app/studio/documentcontroller.cpp" line="514"/>
        <source>the poses were not saved: %1</source>
        <translation>polohy sa neuložili: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="406"/>
        <source>the new controller has no files yet: use Save As… to choose where they go</source>
        <translation>nový riadiaci systém zatiaľ nemá súbory: príkazom Uložiť ako… vyberte, kam sa uložia</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="526"/>
        <source>cannot copy the world: &apos;%1&apos; would overwrite a file of the saved project</source>
        <translation>svet sa nedá skopírovať: &apos;%1&apos; by prepísal súbor ukladaného projektu</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="651"/>
        <location filename="../app/studio/documentcontroller.cpp" line="653"/>
        <source>behaviours</source>
        <translation>správania</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="659"/>
        <location filename="../app/studio/documentcontroller.cpp" line="661"/>
        <source>variables</source>
        <translation>premenné</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="667"/>
        <location filename="../app/studio/documentcontroller.cpp" line="669"/>
        <source>experiment settings</source>
        <translation>nastavenia experimentu</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/documentcontroller.cpp" line="694"/>
        <source>poses of %n body(s)</source>
        <translation>
            <numerusform>polohy %n telesa</numerusform>
            <numerusform>polohy %n telies</numerusform>
            <numerusform>polohy %n telies</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="646"/>
        <source>the autosaved %1 could not be read, the saved file is used: %2</source>
        <translation>automaticky uložené %1 sa nepodarilo prečítať, použije sa uložený súbor: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="706"/>
        <source>the restored behaviours have errors: the simulation runs the saved ones until they are fixed</source>
        <translation>obnovené správania obsahujú chyby: simulácia spúšťa uložené, kým ich neopravíte</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="710"/>
        <source>restored the autosaved %1 of %2 (unsaved: save to keep them)</source>
        <translation>obnovené automaticky uložené %1 projektu %2 (neuložené: ak ich chcete zachovať, uložte ich)</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="711"/>
        <source>changes</source>
        <translation>zmeny</translation>
    </message>
</context>
<context>
    <name>bebal::EvolutionHost</name>
    <message>
        <location filename="../app/studio/evolutionhost.cpp" line="69"/>
        <location filename="../app/studio/evolutionhost.cpp" line="85"/>
        <source>an evolution is already running: stop it first</source>
        <translation>evolúcia už beží: najprv ju zastavte</translation>
    </message>
    <message>
        <location filename="../app/studio/evolutionhost.cpp" line="88"/>
        <source>cannot resume &apos;%1&apos;: %2</source>
        <translation>v &apos;%1&apos; sa nedá pokračovať: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/evolutionhost.cpp" line="125"/>
        <source>movement logs (LOG_MOVEMENT %1) go to %2</source>
        <translation>záznamy pohybu (LOG_MOVEMENT %1) sa ukladajú do %2</translation>
    </message>
    <message>
        <location filename="../app/studio/evolutionhost.cpp" line="131"/>
        <source>movement log of generation %1 failed: %2</source>
        <translation>záznam pohybu generácie %1 zlyhal: %2</translation>
    </message>
</context>
<context>
    <name>bebal::ExperimentController</name>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="101"/>
        <source>evolution: %1</source>
        <translation>evolúcia: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="143"/>
        <source>open an experiment (.exp) to evolve</source>
        <translation>na evolúciu otvorte experiment (.exp)</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="160"/>
        <source>an evolution is already running: stop it first</source>
        <translation>evolúcia už beží: najprv ju zastavte</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="164"/>
        <source>fix the experiment settings first: %1</source>
        <translation>najprv opravte nastavenia experimentu: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="169"/>
        <source>Evolve Unsaved Changes?</source>
        <translation>Vyvíjať s neuloženými zmenami?</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="170"/>
        <source>The project has unsaved changes (%1).</source>
        <translation>Projekt má neuložené zmeny (%1).</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="172"/>
        <source>The run will use the documents as they are in the editors. Its log and checkpoint name the experiment file on disk, so save first to be able to resume the run later.</source>
        <translation>Beh použije dokumenty tak, ako sú v editoroch. Jeho záznam a kontrolný bod odkazujú na súbor experimentu na disku, preto ho najprv uložte, aby ste mohli v behu neskôr pokračovať.</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="174"/>
        <source>Save and Evolve</source>
        <translation>Uložiť a vyvíjať</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="175"/>
        <source>Evolve Without Saving</source>
        <translation>Vyvíjať bez uloženia</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="200"/>
        <source>cannot evolve:
%1</source>
        <translation>evolúcia sa nedá spustiť:
%1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="207"/>
        <source>cannot evolve: %1</source>
        <translation>evolúcia sa nedá spustiť: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="210"/>
        <source>evolving into %1</source>
        <translation>evolúcia do %1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="220"/>
        <source>cannot resume:
%1</source>
        <translation>v behu sa nedá pokračovať:
%1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="228"/>
        <source>resuming %1</source>
        <translation>pokračovanie behu %1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="235"/>
        <source>Evolution paused (running trials finish first)</source>
        <translation>Evolúcia pozastavená (bežiace pokusy sa najprv dokončia)</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="235"/>
        <source>Evolution continues</source>
        <translation>Evolúcia pokračuje</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="241"/>
        <source>Stopping the evolution after the running trials…</source>
        <translation>Evolúcia sa zastaví po bežiacich pokusoch…</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="248"/>
        <source>nothing to replay: run an evolution first</source>
        <translation>nie je čo prehrať: najprv spustite evolúciu</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="256"/>
        <source>replaying generation %1, individual %2 (trial seed %3) in the world view</source>
        <translation>prehráva sa generácia %1, jedinec %2 (semienko pokusu %3) v zobrazení sveta</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="270"/>
        <source>best fitness %1 (generation %2, individual %3)</source>
        <translation>najlepšia fitness %1 (generácia %2, jedinec %3)</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="276"/>
        <source>the evolution failed: %1; the last checkpoint is intact</source>
        <translation>evolúcia zlyhala: %1; posledný kontrolný bod je neporušený</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/experimentcontroller.cpp" line="280"/>
        <source>finished after %n generation(s): %1</source>
        <translation>
            <numerusform>dokončené po %n generácii: %1</numerusform>
            <numerusform>dokončené po %n generáciách: %1</numerusform>
            <numerusform>dokončené po %n generáciách: %1</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="283"/>
        <source>target fitness reached in generation %1: %2</source>
        <translation>cieľová fitness dosiahnutá v generácii %1: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="286"/>
        <source>stopped before the first generation was completed (no checkpoint yet)</source>
        <translation>zastavené pred dokončením prvej generácie (zatiaľ bez kontrolného bodu)</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="287"/>
        <source>stopped; the checkpoint holds generation %1 (Resume… continues it): %2</source>
        <translation>zastavené; kontrolný bod obsahuje generáciu %1 (tlačidlo Pokračovať… v nej pokračuje): %2</translation>
    </message>
</context>
<context>
    <name>bebal::ExperimentPanel</name>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="32"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="35"/>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="36"/>
        <source>%1 h %2 min</source>
        <translation>%1 h %2 min</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="52"/>
        <source>Start</source>
        <translation>Spustiť</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="52"/>
        <location filename="../widgets/experimentpanel.cpp" line="285"/>
        <source>Evolve the experiment&apos;s genes: a new run in LOG_FOLDER/run_NNNN</source>
        <translation>Vyvíjať gény experimentu: nový beh v LOG_FOLDER/run_NNNN</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="53"/>
        <location filename="../widgets/experimentpanel.cpp" line="291"/>
        <source>Pause</source>
        <translation>Pozastaviť</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="53"/>
        <source>Pause the evolution after the running trials (again to continue)</source>
        <translation>Pozastaviť evolúciu po bežiacich pokusoch (opätovným stlačením pokračovať)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="54"/>
        <source>Stop</source>
        <translation>Zastaviť</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="54"/>
        <source>Stop after the running trials; the checkpoint keeps the last completed generation</source>
        <translation>Zastaviť po bežiacich pokusoch; kontrolný bod uchová poslednú dokončenú generáciu</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="55"/>
        <source>Resume…</source>
        <translation>Pokračovať…</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="55"/>
        <source>Continue a stopped or killed run from its folder&apos;s checkpoint</source>
        <translation>Pokračovať v zastavenom alebo prerušenom behu od kontrolného bodu v jeho priečinku</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="56"/>
        <source>Export Best .var…</source>
        <translation>Exportovať najlepší .var…</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="56"/>
        <source>Save the variables with the best individual&apos;s genes</source>
        <translation>Uložiť premenné s génmi najlepšieho jedinca</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="57"/>
        <source>Open Best Controller</source>
        <translation>Otvoriť najlepší ovládač</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="58"/>
        <source>Load the best individual&apos;s controller (best.xml, with its evolved structure) into the behaviour editor, unsaved</source>
        <translation>Načítať ovládač najlepšieho jedinca (best.xml s vyvinutou štruktúrou) do editora správania, neuložený</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="59"/>
        <source>Export Results CSV…</source>
        <translation>Exportovať výsledky CSV…</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="59"/>
        <source>Save a copy of the run&apos;s results.csv</source>
        <translation>Uložiť kópiu súboru results.csv behu</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="60"/>
        <source>Export Chart…</source>
        <translation>Exportovať graf…</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="60"/>
        <source>Save the fitness chart as a PNG image, an SVG drawing or a CSV table</source>
        <translation>Uložiť graf fitness ako obrázok PNG, kresbu SVG alebo tabuľku CSV</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="147"/>
        <source>Trends</source>
        <translation>Trendy</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="149"/>
        <source>Linear trend lines (least squares over the generations) on min, avg and max</source>
        <translation>Lineárne trendové čiary (metóda najmenších štvorcov cez generácie) pre min, priemer a max</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="152"/>
        <source>Compare Runs…</source>
        <translation>Porovnať behy…</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="153"/>
        <source>Overlay several runs&apos; fitness, or show mean ± sd bands over seeds</source>
        <translation>Prekryť fitness viacerých behov alebo zobraziť pásma priemer ± sd cez semienka</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="155"/>
        <source>Heat Map…</source>
        <translation>Tepelná mapa…</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="155"/>
        <source>Where the robots of a run or a generation spent their time</source>
        <translation>Kde roboty behu alebo generácie trávili čas</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="192"/>
        <source>Evolving into %1</source>
        <translation>Evolúcia do %1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="193"/>
        <source>Resumed %1 after generation %2</source>
        <translation>Pokračovanie behu %1 po generácii %2</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="258"/>
        <source>no run yet</source>
        <translation>zatiaľ žiadny beh</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="264"/>
        <source>generation %1/%2 · individual %3/%4</source>
        <translation>generácia %1/%2 · jedinec %3/%4</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="271"/>
        <source> · ETA %1</source>
        <translation> · zostáva %1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="273"/>
        <source> · paused</source>
        <translation> · pozastavené</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="275"/>
        <source> · stopping</source>
        <translation> · zastavuje sa</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="286"/>
        <source>Open an experiment (.exp) to evolve</source>
        <translation>Na evolúciu otvorte experiment (.exp)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="287"/>
        <source>Fix the settings first: %1</source>
        <translation>Najprv opravte nastavenia: %1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="291"/>
        <source>Continue</source>
        <translation>Pokračovať</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="305"/>
        <source>no generation has been evaluated yet: start a run first</source>
        <translation>zatiaľ nebola vyhodnotená žiadna generácia: najprv spustite beh</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="317"/>
        <source>there is no run yet: start one first</source>
        <translation>zatiaľ neexistuje žiadny beh: najprv nejaký spustite</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="321"/>
        <source>cannot read &apos;%1&apos;: %2</source>
        <translation>nedá sa prečítať &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="346"/>
        <source>Resume Run</source>
        <translation>Pokračovať v behu</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="354"/>
        <source>Export Best Individual</source>
        <translation>Exportovať najlepšieho jedinca</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="354"/>
        <source>Variables (*.var)</source>
        <translation>Premenné (*.var)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="356"/>
        <source>exported the best individual (fitness %1) to %2</source>
        <translation>najlepší jedinec (fitness %1) exportovaný do %2</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="362"/>
        <source>Export Results</source>
        <translation>Exportovať výsledky</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="362"/>
        <source>CSV files (*.csv)</source>
        <translation>Súbory CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="364"/>
        <source>exported the results to %1</source>
        <translation>výsledky exportované do %1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="369"/>
        <source>PNG images (*.png)</source>
        <translation>Obrázky PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="371"/>
        <source>Export Chart</source>
        <translation>Exportovať graf</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="372"/>
        <source>PNG images (*.png);;SVG drawings (*.svg);;CSV tables (*.csv)</source>
        <translation>Obrázky PNG (*.png);;Kresby SVG (*.svg);;Tabuľky CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="378"/>
        <source>exported the chart to %1</source>
        <translation>graf exportovaný do %1</translation>
    </message>
</context>
<context>
    <name>bebal::ExperimentSettingsForm</name>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="46"/>
        <source>Probability that two selected parents are crossed over (0–1)</source>
        <translation>Pravdepodobnosť kríženia dvoch vybraných rodičov (0–1)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="47"/>
        <source>Probability that a gene is creep-mutated (0–1, per gene)</source>
        <translation>Pravdepodobnosť, že sa gén zmutuje posunom (0–1, pre každý gén)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="48"/>
        <source>Individuals per generation</source>
        <translation>Jedincov v generácii</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="49"/>
        <source>The fittest individuals copied unchanged into the next generation (less than the population)</source>
        <translation>Najlepší jedinci skopírovaní bez zmeny do ďalšej generácie (menej ako populácia)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="50"/>
        <source>Individuals drawn for each tournament selection (at most the population)</source>
        <translation>Jedinci vybraní do každého turnajového výberu (najviac populácia)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="51"/>
        <source>Probability that the fitter individual wins a duel of the tournament (0–1)</source>
        <translation>Pravdepodobnosť, že zdatnejší jedinec vyhrá súboj v turnaji (0–1)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="52"/>
        <source>Creep mutation step as a fraction of the gene&apos;s range (above 0, at most 1)</source>
        <translation>Krok mutácie posunom ako podiel rozsahu génu (nad 0, najviac 1)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="54"/>
        <source>Generations to evaluate</source>
        <translation>Počet generácií na vyhodnotenie</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="55"/>
        <source>Trials per individual; the fitness is their average</source>
        <translation>Pokusy na jedinca; fitness je ich priemer</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="56"/>
        <source>Evaluation threads; results are identical for any number</source>
        <translation>Vlákna vyhodnocovania; výsledky sú rovnaké pri akomkoľvek počte</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="57"/>
        <source>all cores</source>
        <translation>všetky jadrá</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="62"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="63"/>
        <source>the world&apos;s quit_time</source>
        <translation>quit_time sveta</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="64"/>
        <source>MAX_SIM_TIME: simulated seconds per trial</source>
        <translation>MAX_SIM_TIME: simulované sekundy na pokus</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="68"/>
        <source>SEED: seeds the GA and every trial (a whole number)</source>
        <translation>SEED: semienko pre GA a každý pokus (celé číslo)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="71"/>
        <location filename="../widgets/experimentsettingsform.cpp" line="78"/>
        <source>none</source>
        <translation>nenastavené</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="72"/>
        <source>TARGET_FITNESS: stop as soon as a generation&apos;s best reaches it (empty = run all generations)</source>
        <translation>TARGET_FITNESS: zastaviť, hneď ako ju dosiahne najlepší jedinec generácie (prázdne = spustiť všetky generácie)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="75"/>
        <source>FITNESS: an expression over the trial metrics and the variables, e.g. NR_OF_BLOCKS_DROPPED * 100</source>
        <translation>FITNESS: výraz z metrík pokusu a premenných, napr. NR_OF_BLOCKS_DROPPED * 100</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="79"/>
        <source>ABORT: ends a trial early when it holds, e.g. GRIPPER_HOLDING</source>
        <translation>ABORT: predčasne ukončí pokus, keď platí, napr. GRIPPER_HOLDING</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="94"/>
        <source>Population</source>
        <translation>Populácia</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="95"/>
        <source>Generations</source>
        <translation>Generácie</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="96"/>
        <source>Elite</source>
        <translation>Elita</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="97"/>
        <source>Crossover rate</source>
        <translation>Miera kríženia</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="98"/>
        <source>Mutation rate</source>
        <translation>Miera mutácie</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="99"/>
        <source>Creep</source>
        <translation>Krok mutácie</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="100"/>
        <source>Tournament size</source>
        <translation>Veľkosť turnaja</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="101"/>
        <source>Tournament p</source>
        <translation>p turnaja</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="102"/>
        <source>Trials</source>
        <translation>Pokusy</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="103"/>
        <source>Max sim time</source>
        <translation>Max. čas simulácie</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="104"/>
        <source>Seed</source>
        <translation>Semienko</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="105"/>
        <source>Threads</source>
        <translation>Vlákna</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="106"/>
        <source>Fitness</source>
        <translation>Fitness</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="107"/>
        <source>Abort</source>
        <translation>Ukončenie</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="108"/>
        <source>Target fitness</source>
        <translation>Cieľová fitness</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="220"/>
        <source>Open an experiment (.exp) to evolve its genes.</source>
        <translation>Otvorte experiment (.exp), aby ste mohli vyvíjať jeho gény.</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="222"/>
        <source>&lt;b&gt;No genes yet&lt;/b&gt;: tick the variables to evolve in the Variables table.</source>
        <translation>&lt;b&gt;Zatiaľ žiadne gény&lt;/b&gt;: v tabuľke Premenné zaškrtnite premenné, ktoré sa majú vyvíjať.</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="224"/>
        <source>&lt;b&gt;Genes&lt;/b&gt; (set in the Variables table): %1</source>
        <translation>&lt;b&gt;Gény&lt;/b&gt; (nastavené v tabuľke Premenné): %1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="284"/>
        <source>FITNESS is empty: write the fitness as an expression, e.g. NR_OF_BLOCKS_DROPPED * 100</source>
        <translation>FITNESS je prázdne: zapíšte fitness ako výraz, napr. NR_OF_BLOCKS_DROPPED * 100</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="293"/>
        <source>column %1: %2</source>
        <translation>stĺpec %1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="312"/>
        <source>SEED is empty: give a whole number, e.g. 1</source>
        <translation>SEED je prázdne: zadajte celé číslo, napr. 1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="313"/>
        <source>SEED must be a whole number from 0 to %1</source>
        <translation>SEED musí byť celé číslo od 0 do %1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="330"/>
        <source>TARGET_FITNESS must be a number such as 95.5, or empty for none</source>
        <translation>TARGET_FITNESS musí byť číslo, napríklad 95.5, alebo prázdne, ak nemá byť žiadne</translation>
    </message>
</context>
<context>
    <name>bebal::FitnessChart</name>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="54"/>
        <source>Fitness per generation</source>
        <translation>Fitness podľa generácií</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="59"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="60"/>
        <source>avg</source>
        <translation>priemer</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="61"/>
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="63"/>
        <source>generation</source>
        <translation>generácia</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="66"/>
        <source>fitness</source>
        <translation>fitness</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="78"/>
        <source>%1 trend</source>
        <translation>trend %1</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="89"/>
        <source>linear trend</source>
        <translation>lineárny trend</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="225"/>
        <location filename="../widgets/fitnesschart.cpp" line="230"/>
        <source>Minimum, average and maximum fitness per generation (Bebal Studio)</source>
        <translation>Minimálna, priemerná a maximálna fitness podľa generácií (Bebal Studio)</translation>
    </message>
</context>
<context>
    <name>bebal::HeatMapDialog</name>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="25"/>
        <source>Trajectory Heat Map</source>
        <translation>Tepelná mapa trajektórií</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="28"/>
        <source>run folder (LOG_FOLDER/run_NNNN)</source>
        <translation>priečinok behu (LOG_FOLDER/run_NNNN)</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="31"/>
        <source>all generations</source>
        <translation>všetky generácie</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="32"/>
        <source>generation </source>
        <translation>generácia </translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="38"/>
        <source> m cells</source>
        <translation> m bunky</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="43"/>
        <source>Browse…</source>
        <translation>Prehľadávať…</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="44"/>
        <source>Show</source>
        <translation>Zobraziť</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="46"/>
        <source>Export PNG…</source>
        <translation>Exportovať PNG…</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="47"/>
        <source>Export CSV…</source>
        <translation>Exportovať CSV…</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="68"/>
        <source>Run Folder</source>
        <translation>Priečinok behu</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="87"/>
        <source>open the experiment&apos;s world first: the heat map is drawn over it</source>
        <translation>najprv otvorte svet experimentu: tepelná mapa sa kreslí cez neho</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/heatmapdialog.cpp" line="102"/>
        <source>%n movement log(s), %1 positions (%2 robot-seconds at %3 s per cycle)</source>
        <translation>
            <numerusform>%n záznam pohybu, %1 polôh (%2 robotosekúnd pri %3 s na cyklus)</numerusform>
            <numerusform>%n záznamy pohybu, %1 polôh (%2 robotosekúnd pri %3 s na cyklus)</numerusform>
            <numerusform>%n záznamov pohybu, %1 polôh (%2 robotosekúnd pri %3 s na cyklus)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="107"/>
        <source>; %1 outside the arena, not drawn</source>
        <translation>; %1 mimo arény, nevykreslené</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="126"/>
        <source>nothing to export: show a run&apos;s heat map first</source>
        <translation>nie je čo exportovať: najprv zobrazte tepelnú mapu behu</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="132"/>
        <source>Export Heat Map Grid</source>
        <translation>Exportovať mriežku tepelnej mapy</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="132"/>
        <source>Export Heat Map</source>
        <translation>Exportovať tepelnú mapu</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="133"/>
        <source>CSV tables (*.csv)</source>
        <translation>Tabuľky CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="133"/>
        <source>PNG images (*.png)</source>
        <translation>Obrázky PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="142"/>
        <source>exported to %1</source>
        <translation>exportované do %1</translation>
    </message>
</context>
<context>
    <name>bebal::HeatMapView</name>
    <message>
        <location filename="../widgets/heatmapview.cpp" line="86"/>
        <source>control cycles per %1 m cell (log scale)</source>
        <translation>riadiace cykly na bunku %1 m (logaritmická mierka)</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapview.cpp" line="134"/>
        <source>cannot encode the heat map as PNG for &apos;%1&apos;</source>
        <translation>tepelná mapa sa nedá zakódovať ako PNG pre &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>bebal::LiveProgramUpdater</name>
    <message>
        <location filename="../app/studio/liveprogramupdater.cpp" line="60"/>
        <source>the behaviours have errors: the simulation keeps running the last valid behaviours</source>
        <translation>správania obsahujú chyby: simulácia ďalej spúšťa posledné platné správania</translation>
    </message>
    <message>
        <location filename="../app/studio/liveprogramupdater.cpp" line="61"/>
        <source>the behaviours have errors (%1): the simulation keeps running the last valid behaviours</source>
        <translation>správania obsahujú chyby (%1): simulácia ďalej spúšťa posledné platné správania</translation>
    </message>
    <message>
        <location filename="../app/studio/liveprogramupdater.cpp" line="62"/>
        <source>The behaviours have errors: the simulation keeps running the last valid ones</source>
        <translation>Správania obsahujú chyby: simulácia ďalej spúšťa posledné platné</translation>
    </message>
    <message>
        <location filename="../app/studio/liveprogramupdater.cpp" line="89"/>
        <source>The behaviours are valid again</source>
        <translation>Správania sú opäť platné</translation>
    </message>
    <message>
        <location filename="../app/studio/liveprogramupdater.cpp" line="96"/>
        <source>The behaviours are valid again: the simulation runs them</source>
        <translation>Správania sú opäť platné: simulácia ich spúšťa</translation>
    </message>
    <message>
        <location filename="../app/studio/liveprogramupdater.cpp" line="97"/>
        <source>The simulation runs the edited behaviours</source>
        <translation>Simulácia spúšťa upravené správania</translation>
    </message>
</context>
<context>
    <name>bebal::LiveSession</name>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="270"/>
        <location filename="../core/experiment/livesession.cpp" line="536"/>
        <source>the simulation stopped at %1 s: %2</source>
        <translation>simulácia sa zastavila v čase %1 s: %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="272"/>
        <location filename="../core/experiment/livesession.cpp" line="540"/>
        <source>the simulation stopped at %1 s: unknown error in a behaviour</source>
        <translation>simulácia sa zastavila v čase %1 s: neznáma chyba v správaní</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="324"/>
        <source>the trial was over: started again from the beginning</source>
        <translation>pokus sa skončil: spustený znova od začiatku</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="368"/>
        <source>the trial is over at %1 s: reset to run it again</source>
        <translation>pokus skončil v čase %1 s: ak ho chcete spustiť znova, resetujte ho</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="402"/>
        <source>variable &apos;%1&apos; is not used by the behaviours: the running simulation is unchanged</source>
        <translation>premennú &apos;%1&apos; správania nepoužívajú: bežiaca simulácia sa nemení</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="406"/>
        <source>variable &apos;%1&apos; must be a finite number</source>
        <translation>premenná &apos;%1&apos; musí byť konečné číslo</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="421"/>
        <source>pause the simulation to move robots and blocks</source>
        <translation>ak chcete presúvať roboty a kocky, pozastavte simuláciu</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="447"/>
        <source>block &apos;%1&apos; is held by a robot: open its gripper first</source>
        <translation>kocku &apos;%1&apos; drží robot: najprv otvorte jeho chápadlo</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="482"/>
        <source>the edited behaviours control a robot this world does not have: the simulation keeps its program</source>
        <translation>upravené správania ovládajú robota, ktorého tento svet nemá: simulácia si ponechá svoj program</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="494"/>
        <source>the edited behaviours could not start: %1</source>
        <translation>upravené správania sa nepodarilo spustiť: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="497"/>
        <source>the edited behaviours could not start: unknown error in a behaviour</source>
        <translation>upravené správania sa nepodarilo spustiť: neznáma chyba v správaní</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="522"/>
        <source>the robots run the edited behaviours from %1 s</source>
        <translation>roboty vykonávajú upravené správania od času %1 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="554"/>
        <source>the trial is over at %1 s</source>
        <translation>pokus skončil v čase %1 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="576"/>
        <source>the movement log could not be written: %1</source>
        <translation>záznam pohybu sa nepodarilo zapísať: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="578"/>
        <source>movement log of the trial up to %1 s written to %2</source>
        <translation>záznam pohybu pokusu do času %1 s bol zapísaný do %2</translation>
    </message>
</context>
<context>
    <name>bebal::LogConsole</name>
    <message>
        <location filename="../widgets/logconsole.cpp" line="27"/>
        <source>debug</source>
        <translation>ladenie</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="29"/>
        <location filename="../widgets/logconsole.cpp" line="36"/>
        <source>info</source>
        <translation>info</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="31"/>
        <source>warning</source>
        <translation>varovanie</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="34"/>
        <source>error</source>
        <translation>chyba</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="49"/>
        <source>Everything</source>
        <translation>Všetko</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="50"/>
        <source>Info and above</source>
        <translation>Informácie a vyššie</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="51"/>
        <source>Warnings and errors</source>
        <translation>Varovania a chyby</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="52"/>
        <source>Errors only</source>
        <translation>Iba chyby</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="54"/>
        <source>Lowest level shown</source>
        <translation>Najnižšia zobrazená úroveň</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="56"/>
        <source>Clear</source>
        <translation>Vymazať</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="57"/>
        <source>Forget every entry</source>
        <translation>Zabudnúť všetky záznamy</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="58"/>
        <source>Show:</source>
        <translation>Zobraziť:</translation>
    </message>
</context>
<context>
    <name>bebal::MainWindow</name>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="115"/>
        <source>New &amp;Controller…</source>
        <translation>Nový &amp;riadiaci systém…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="116"/>
        <source>Start a new controller from a template for the open world (or for a world you choose)</source>
        <translation>Začať nový riadiaci systém zo šablóny pre otvorený svet (alebo pre svet, ktorý vyberiete)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="117"/>
        <source>New &amp;Experiment…</source>
        <translation>Nový &amp;experiment…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="118"/>
        <source>Write a new experiment folder for a world: robots, starter controller and GA settings</source>
        <translation>Vytvoriť nový priečinok experimentu pre svet: roboty, počiatočný riadiaci systém a nastavenia GA</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="119"/>
        <source>&amp;Open…</source>
        <translation>&amp;Otvoriť…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="120"/>
        <source>Open an experiment (.exp) or any of its files (.xml, .var, .world, .cfg)</source>
        <translation>Otvoriť experiment (.exp) alebo ktorýkoľvek z jeho súborov (.xml, .var, .world, .cfg)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="121"/>
        <source>Open &amp;Folder…</source>
        <translation>Otvoriť &amp;priečinok…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="122"/>
        <source>Open an experiment folder</source>
        <translation>Otvoriť priečinok experimentu</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="123"/>
        <source>&amp;Reload from Disk</source>
        <translation>Znovu načítať z &amp;disku</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="124"/>
        <source>Open the project&apos;s files again</source>
        <translation>Znovu otvoriť súbory projektu</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="125"/>
        <source>&amp;Save</source>
        <translation>&amp;Uložiť</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="126"/>
        <source>Save the changed behaviours, variables, experiment and world poses</source>
        <translation>Uložiť zmenené správania, premenné, experiment a polohy vo svete</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="127"/>
        <source>Save &amp;As…</source>
        <translation>Uložiť &amp;ako…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="128"/>
        <source>Save the behaviours, variables and experiment under a new name</source>
        <translation>Uložiť správania, premenné a experiment pod novým názvom</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="129"/>
        <source>&amp;Close Project</source>
        <translation>&amp;Zavrieť projekt</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="129"/>
        <source>Close the project</source>
        <translation>Zavrieť projekt</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="130"/>
        <source>&amp;Quit</source>
        <translation>&amp;Koniec</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="130"/>
        <source>Quit Bebal Studio</source>
        <translation>Ukončiť Bebal Studio</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="131"/>
        <source>&amp;Undo</source>
        <translation>&amp;Späť</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="134"/>
        <source>&amp;Redo</source>
        <translation>&amp;Znova</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="137"/>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Klávesové skratky</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="137"/>
        <source>List the keyboard shortcuts</source>
        <translation>Zobraziť zoznam klávesových skratiek</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="138"/>
        <source>&amp;About Bebal Studio</source>
        <translation>&amp;O programe Bebal Studio</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="138"/>
        <source>Version and licence</source>
        <translation>Verzia a licencia</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="139"/>
        <source>&amp;Plugins…</source>
        <translation>&amp;Zásuvné moduly…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="139"/>
        <source>The plugins the studio loads at start-up</source>
        <translation>Zásuvné moduly, ktoré štúdio načíta pri spustení</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="140"/>
        <source>About &amp;Qt</source>
        <translation>O &amp;Qt</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="140"/>
        <source>The Qt version in use</source>
        <translation>Používaná verzia Qt</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="145"/>
        <source>Play/Pause</source>
        <translation>Spustiť/Pozastaviť</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="163"/>
        <source>Behaviours</source>
        <translation>Správania</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="164"/>
        <source>Variables</source>
        <translation>Premenné</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="167"/>
        <source>Project</source>
        <translation>Projekt</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="172"/>
        <source>Robot</source>
        <translation>Robot</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="173"/>
        <source>Log</source>
        <translation>Protokol</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="174"/>
        <source>Experiment</source>
        <translation>Experiment</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="185"/>
        <source>Timeline</source>
        <translation>Časová os</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="188"/>
        <source>Breakpoints</source>
        <translation>Body prerušenia</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="191"/>
        <source>Watches</source>
        <translation>Sledovanie</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="199"/>
        <source>File</source>
        <translation>Súbor</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="205"/>
        <source>View</source>
        <translation>Zobrazenie</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="222"/>
        <source>&amp;File</source>
        <translation>&amp;Súbor</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="226"/>
        <source>Open &amp;Recent</source>
        <translation>Otvoriť &amp;nedávne</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="235"/>
        <source>&amp;Edit</source>
        <translation>&amp;Upraviť</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="240"/>
        <source>P&amp;references</source>
        <translation>&amp;Predvoľby</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="242"/>
        <source>&amp;View</source>
        <translation>&amp;Zobraziť</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="250"/>
        <source>&amp;Simulation</source>
        <translation>Si&amp;mulácia</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="257"/>
        <source>&amp;Help</source>
        <translation>&amp;Pomocník</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="297"/>
        <source>The trial is over at %1 s (reset to run it again)</source>
        <translation>Pokus skončil v čase %1 s (resetom ho spustíte znova)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="318"/>
        <source>x %1 m  y %2 m</source>
        <translation>x %1 m  y %2 m</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="347"/>
        <source>Could not save</source>
        <translation>Nepodarilo sa uložiť</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="351"/>
        <source>saved %1</source>
        <translation>uložené: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="352"/>
        <source>Nothing to save</source>
        <translation>Nie je čo uložiť</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/mainwindow.cpp" line="352"/>
        <source>Saved %n file(s)</source>
        <translation>
            <numerusform>Uložený %n súbor</numerusform>
            <numerusform>Uložené %n súbory</numerusform>
            <numerusform>Uložených %n súborov</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="384"/>
        <source>opened %1</source>
        <translation>otvorené: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="409"/>
        <source>Opened %1</source>
        <translation>Otvorené: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="414"/>
        <source>could not open %1:</source>
        <translation>nepodarilo sa otvoriť %1:</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="421"/>
        <source>Could not open</source>
        <translation>Nepodarilo sa otvoriť</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="421"/>
        <source>%1 could not be opened; nothing was changed.</source>
        <translation>%1 sa nepodarilo otvoriť; nič sa nezmenilo.</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="424"/>
        <source>
… and %1 more</source>
        <translation>
… a ďalších %1</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="437"/>
        <source>%1 needs plugins the studio has not loaded: %2</source>
        <translation>%1 potrebuje zásuvné moduly, ktoré štúdio nenačítalo: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="439"/>
        <source>Plugins missing</source>
        <translation>Chýbajúce zásuvné moduly</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="440"/>
        <source>%1 names plugins in its PLUGINS line that do not exist:
%2

Build them first (docs/extending.md); nothing was opened.</source>
        <translation>%1 uvádza v riadku PLUGINS zásuvné moduly, ktoré neexistujú:
%2

Najprv ich zostavte (docs/extending.md); nič sa neotvorilo.</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="445"/>
        <source>Load plugins</source>
        <translation>Načítať zásuvné moduly</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="446"/>
        <source>%1 needs plugins the studio has not loaded:
%2</source>
        <translation>%1 potrebuje zásuvné moduly, ktoré štúdio nenačítalo:
%2</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="447"/>
        <source>Plugins are loaded when the studio starts. Restart the studio with them and open %1?</source>
        <translation>Zásuvné moduly sa načítavajú pri spustení štúdia. Reštartovať štúdio s nimi a otvoriť %1?</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="448"/>
        <source>Restart with Plugins</source>
        <translation>Reštartovať so zásuvnými modulmi</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="465"/>
        <source>Open</source>
        <translation>Otvoriť</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="472"/>
        <source>Open Experiment Folder</source>
        <translation>Otvoriť priečinok experimentu</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="483"/>
        <source>Save Project As</source>
        <translation>Uložiť projekt ako</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="483"/>
        <location filename="../app/studio/mainwindow.cpp" line="508"/>
        <source>Experiments (*.exp)</source>
        <translation>Experimenty (*.exp)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="508"/>
        <source>Save the New Controller As</source>
        <translation>Uložiť nový riadiaci systém ako</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="519"/>
        <source>New Controller for a World</source>
        <translation>Nový riadiaci systém pre svet</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="520"/>
        <source>Stage worlds and Player configs (*.world *.cfg);;All files (*)</source>
        <translation>Svety Stage a konfigurácie Player (*.world *.cfg);;Všetky súbory (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="551"/>
        <source>Clear List</source>
        <translation>Vymazať zoznam</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="663"/>
        <source>Bebal Studio</source>
        <translation>Bebal Studio</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="663"/>
        <source>%1 — Bebal Studio</source>
        <translation>%1 — Bebal Studio</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="683"/>
        <source>Keyboard Shortcuts</source>
        <translation>Klávesové skratky</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="684"/>
        <source>&lt;table&gt;%1&lt;/table&gt;&lt;p&gt;In the world view: wheel zooms around the cursor, dragging empty space pans, clicking a robot inspects it, dragging a robot or block moves it while paused (Shift+drag turns it).&lt;/p&gt;</source>
        <translation>&lt;table&gt;%1&lt;/table&gt;&lt;p&gt;V zobrazení sveta: kolieskom myši približujete okolo kurzora, ťahaním prázdneho miesta posúvate pohľad, kliknutím na robota zobrazíte jeho senzory, ťahaním robota alebo bloku ho počas pozastavenia presuniete (Shift+ťahanie ho otáča).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="702"/>
        <source>plugin list saved: it takes effect when the studio starts again</source>
        <translation>zoznam zásuvných modulov uložený: prejaví sa pri ďalšom spustení štúdia</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="711"/>
        <source>About Bebal Studio</source>
        <translation>O programe Bebal Studio</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="712"/>
        <source>&lt;h3&gt;Bebal Studio %1&lt;/h3&gt;&lt;p&gt;Design behaviour-based robot controllers, watch them in an embedded 2D simulator and evolve their parameters with a genetic algorithm.&lt;/p&gt;&lt;p&gt;A re-creation of the 2009 Bebal library.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Bebal Studio %1&lt;/h3&gt;&lt;p&gt;Navrhujte riadiace systémy robotov založené na správaní, sledujte ich vo vstavanom 2D simulátore a vyvíjajte ich parametre genetickým algoritmom.&lt;/p&gt;&lt;p&gt;Nová realizácia knižnice Bebal z roku 2009.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="743"/>
        <source>Evolution Running</source>
        <translation>Evolúcia beží</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="744"/>
        <source>An evolution is running. Quit anyway? It stops after the running trials; Resume… continues it from its last completed generation.</source>
        <translation>Beží evolúcia. Napriek tomu skončiť? Zastaví sa po bežiacich pokusoch; Pokračovať… v nej pokračuje od poslednej dokončenej generácie.</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="761"/>
        <source>Export &amp;Video…</source>
        <translation>Exportovať &amp;video…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="763"/>
        <source>Film the trial as the world view shows it (.mp4 or .avi)</source>
        <translation>Natočiť pokus tak, ako ho ukazuje zobrazenie sveta (.mp4 alebo .avi)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="768"/>
        <source>&amp;Analysis</source>
        <translation>&amp;Analýza</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="769"/>
        <source>&amp;Compare Runs…</source>
        <translation>&amp;Porovnať behy…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="775"/>
        <source>Trajectory &amp;Heat Map…</source>
        <translation>&amp;Tepelná mapa trajektórií…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="795"/>
        <source>could not load %1 into the editor:</source>
        <translation>%1 sa nepodarilo načítať do editora:</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="800"/>
        <source>loaded the best controller %1 into the editor (unsaved: Save writes it as the project&apos;s behaviours; Undo takes it back)</source>
        <translation>najlepší ovládač %1 načítaný do editora (neuložený: Uložiť ho zapíše ako správania projektu; Späť ho vráti)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="811"/>
        <source>compare runs: %1</source>
        <translation>porovnanie behov: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="827"/>
        <source>heat map: %1</source>
        <translation>tepelná mapa: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="838"/>
        <source>export video: open a world or an experiment first</source>
        <translation>export videa: najprv otvorte svet alebo experiment</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="863"/>
        <source>export video: %1 frames, codec %2</source>
        <translation>export videa: %1 snímok, kodek %2</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="865"/>
        <source>export video: %1</source>
        <translation>export videa: %1</translation>
    </message>
</context>
<context>
    <name>bebal::NewControllerDialog</name>
    <message>
        <location filename="../widgets/newcontrollerdialog.cpp" line="18"/>
        <source>New Controller</source>
        <translation>Nový riadiaci systém</translation>
    </message>
    <message>
        <location filename="../widgets/newcontrollerdialog.cpp" line="19"/>
        <source>A new, unsaved controller for the robots of &lt;b&gt;%1&lt;/b&gt;. Pick a starter template; it runs at once, and Save asks where to write its files.</source>
        <translation>Nový, neuložený riadiaci systém pre roboty sveta &lt;b&gt;%1&lt;/b&gt;. Vyberte počiatočnú šablónu; hneď sa spustí a pri uložení sa opýta, kam zapísať jeho súbory.</translation>
    </message>
    <message>
        <location filename="../widgets/newcontrollerdialog.cpp" line="27"/>
        <source>&amp;Template:</source>
        <translation>Ša&amp;blóna:</translation>
    </message>
    <message>
        <location filename="../widgets/newcontrollerdialog.cpp" line="29"/>
        <source>&amp;Robots to control:</source>
        <translation>&amp;Riadené roboty:</translation>
    </message>
    <message>
        <location filename="../widgets/newcontrollerdialog.cpp" line="35"/>
        <source>&amp;Create</source>
        <translation>&amp;Vytvoriť</translation>
    </message>
</context>
<context>
    <name>bebal::NewExperimentWizard</name>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="64"/>
        <location filename="../widgets/newexperimentwizard.cpp" line="337"/>
        <source>New Experiment</source>
        <translation>Nový experiment</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="78"/>
        <source>World</source>
        <translation>Svet</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="79"/>
        <source>The Stage world (.world) or Player configuration (.cfg) to experiment in, and where the experiment goes.</source>
        <translation>Svet Stage (.world) alebo konfigurácia Player (.cfg), v ktorej sa experimentuje, a kam sa experiment uloží.</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="88"/>
        <source>&amp;Browse…</source>
        <translation>&amp;Prehľadávať…</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="89"/>
        <source>Br&amp;owse…</source>
        <translation>Pre&amp;hľadávať…</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="91"/>
        <source>&amp;World file:</source>
        <translation>Súbor &amp;sveta:</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="93"/>
        <source>&amp;Name:</source>
        <translation>&amp;Názov:</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="94"/>
        <source>&amp;Folder:</source>
        <translation>P&amp;riečinok:</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="95"/>
        <source>The folder gets NAME.exp, NAME.xml and NAME.var; the experiment names the world where it is (its includes and bitmaps stay beside it).</source>
        <translation>Do priečinka sa zapíšu NAME.exp, NAME.xml a NAME.var; experiment odkazuje na svet tam, kde je (jeho vložené súbory a bitmapy zostávajú pri ňom).</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="102"/>
        <source>World for the Experiment</source>
        <translation>Svet pre experiment</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="103"/>
        <source>Stage worlds and Player configs (*.world *.cfg);;All files (*)</source>
        <translation>Svety Stage a konfigurácie Player (*.world *.cfg);;Všetky súbory (*)</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="108"/>
        <source>Folder for the Experiment</source>
        <translation>Priečinok pre experiment</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="135"/>
        <source>Robots</source>
        <translation>Roboty</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="136"/>
        <source>The robots the new controller drives; the others stay where they are.</source>
        <translation>Roboty, ktoré nový riadiaci systém riadi; ostatné zostanú, kde sú.</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="150"/>
        <source>Controller</source>
        <translation>Riadiaci systém</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="151"/>
        <source>The starter controller: it validates and runs at once, and its variables are the genes to evolve.</source>
        <translation>Počiatočný riadiaci systém: hneď prejde kontrolou a beží a jeho premenné sú gény na evolúciu.</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="162"/>
        <source>Evolution</source>
        <translation>Evolúcia</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="163"/>
        <source>The genetic algorithm&apos;s main settings, and how long each trial runs.</source>
        <translation>Hlavné nastavenia genetického algoritmu a dĺžka každého pokusu.</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="181"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="185"/>
        <source>The rest are the thesis&apos;s: crossover 0.8, mutation 0.5, 2 elites, tournaments of 2. The Experiment dock changes any of them later.</source>
        <translation>Ostatné sú podľa diplomovej práce: kríženie 0.8, mutácia 0.5, 2 elitní jedinci, turnaje po 2. Ktorékoľvek z nich neskôr zmeníte v paneli Experiment.</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="189"/>
        <source>&amp;Population:</source>
        <translation>&amp;Populácia:</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="190"/>
        <source>&amp;Generations:</source>
        <translation>&amp;Generácie:</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="191"/>
        <source>&amp;Seed:</source>
        <translation>&amp;Semienko:</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="192"/>
        <source>Simulated &amp;time per trial:</source>
        <translation>Simulovaný &amp;čas pokusu:</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/newexperimentwizard.cpp" line="234"/>
        <location filename="../widgets/newexperimentwizard.cpp" line="287"/>
        <source>%n robot(s) in a %1 × %2 m world.</source>
        <translation>
            <numerusform>%n robot vo svete %1 × %2 m.</numerusform>
            <numerusform>%n roboty vo svete %1 × %2 m.</numerusform>
            <numerusform>%n robotov vo svete %1 × %2 m.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="259"/>
        <location filename="../widgets/newexperimentwizard.cpp" line="265"/>
        <source>choose a world file</source>
        <translation>vyberte súbor sveta</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="261"/>
        <source>loading the world…</source>
        <translation>načítava sa svet…</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="267"/>
        <source>this world has no robots (position models) to control</source>
        <translation>tento svet nemá roboty (modely position), ktoré by sa dali riadiť</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="271"/>
        <source>give the experiment a name that can be a file name</source>
        <translation>dajte experimentu názov, ktorý môže byť názvom súboru</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="273"/>
        <source>choose a folder</source>
        <translation>vyberte priečinok</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="277"/>
        <source>%1 exists already: choose another name or folder</source>
        <translation>%1 už existuje: vyberte iný názov alebo priečinok</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="293"/>
        <source>Finish writes %1.exp, .xml and .var into %2 and opens the experiment.</source>
        <translation>Dokončenie zapíše %1.exp, .xml a .var do %2 a otvorí experiment.</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="335"/>
        <source>Nothing was written: %1</source>
        <translation>Nič sa nezapísalo: %1</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="337"/>
        <source>The experiment could not be written.

%1</source>
        <translation>Experiment sa nepodarilo zapísať.

%1</translation>
    </message>
</context>
<context>
    <name>bebal::PluginsDialog</name>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="18"/>
        <source>Plugins</source>
        <translation>Zásuvné moduly</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="20"/>
        <source>Plugins add sensors, behaviours, fitness functions and abort conditions. Changes take effect when the studio starts again.</source>
        <translation>Zásuvné moduly pridávajú senzory, správania, fitness funkcie a podmienky prerušenia. Zmeny sa prejavia pri ďalšom spustení štúdia.</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="28"/>
        <source>&amp;Add…</source>
        <translation>&amp;Pridať…</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="29"/>
        <source>&amp;Remove</source>
        <translation>&amp;Odstrániť</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="39"/>
        <source>Add Plugin</source>
        <translation>Pridať zásuvný modul</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="39"/>
        <source>Plugins (*.so)</source>
        <translation>Zásuvné moduly (*.so)</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="52"/>
        <source>loaded</source>
        <translation>načítaný</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="56"/>
        <source>not loaded yet</source>
        <translation>zatiaľ nenačítaný</translation>
    </message>
</context>
<context>
    <name>bebal::PopulationModel</name>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="42"/>
        <location filename="../widgets/populationmodel.cpp" line="158"/>
        <source>failed</source>
        <translation>zlyhal</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="42"/>
        <source>FITNESS %1 = %2</source>
        <translation>FITNESS %1 = %2</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="44"/>
        <source>terms (they add up to the fitness):</source>
        <translation>členy (ich súčet je fitness):</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="44"/>
        <source>linearised contribution of each metric (m · ∂f/∂m):</source>
        <translation>linearizovaný príspevok každej metriky (m · ∂f/∂m):</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="50"/>
        <source>metrics (mean over the trials):</source>
        <translation>metriky (priemer cez pokusy):</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="175"/>
        <source>failed: %1 (fitness 0)</source>
        <translation>zlyhal: %1 (fitness 0)</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="183"/>
        <source>double-click to replay individual %1 of generation %2 in the world view</source>
        <translation>dvojitým kliknutím prehráte jedinca %1 z generácie %2 v zobrazení sveta</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="199"/>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="201"/>
        <source>fitness</source>
        <translation>fitness</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="203"/>
        <source>time (ms)</source>
        <translation>čas (ms)</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="205"/>
        <source>sim (s)</source>
        <translation>sim. (s)</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="215"/>
        <source>The individual&apos;s index in its generation</source>
        <translation>Poradie jedinca v jeho generácii</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="217"/>
        <source>Fitness, averaged over the trials (0 if a trial failed)</source>
        <translation>Fitness, priemer cez pokusy (0, ak niektorý pokus zlyhal)</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="219"/>
        <source>Wall time of the individual&apos;s trials, milliseconds</source>
        <translation>Reálny čas pokusov jedinca v milisekundách</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="221"/>
        <source>Simulated time of the individual&apos;s trials, seconds</source>
        <translation>Simulovaný čas pokusov jedinca v sekundách</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="224"/>
        <source>The term &apos;%1&apos; of FITNESS for this individual (the terms add up to its fitness)</source>
        <translation>Člen &apos;%1&apos; výrazu FITNESS pre tohto jedinca (súčet členov je jeho fitness)</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="226"/>
        <source>The linearised contribution of %1 to this individual&apos;s fitness, m · ∂f/∂m (what 1 % more of it would add, × 100)</source>
        <translation>Linearizovaný príspevok %1 k fitness tohto jedinca, m · ∂f/∂m (koľko by pridalo jej zvýšenie o 1 %, × 100)</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="229"/>
        <source>Gene %1</source>
        <translation>Gén %1</translation>
    </message>
</context>
<context>
    <name>bebal::PopulationTable</name>
    <message>
        <location filename="../widgets/populationtable.cpp" line="36"/>
        <source>Double-click an individual to replay its trial in the world view</source>
        <translation>Dvojitým kliknutím na jedinca prehráte jeho pokus v zobrazení sveta</translation>
    </message>
    <message>
        <location filename="../widgets/populationtable.cpp" line="46"/>
        <source>Replay</source>
        <translation>Prehrať</translation>
    </message>
    <message>
        <location filename="../widgets/populationtable.cpp" line="81"/>
        <source>Population: no generation evaluated yet</source>
        <translation>Populácia: zatiaľ nebola vyhodnotená žiadna generácia</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/populationtable.cpp" line="83"/>
        <source>Population of generation %1: %n individual(s) evaluated</source>
        <translation>
            <numerusform>Populácia generácie %1: vyhodnotený %n jedinec</numerusform>
            <numerusform>Populácia generácie %1: vyhodnotení %n jedinci</numerusform>
            <numerusform>Populácia generácie %1: vyhodnotených %n jedincov</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>bebal::ProjectDock</name>
    <message>
        <location filename="../widgets/projectdock.cpp" line="52"/>
        <source>No project is open.</source>
        <translation>Nie je otvorený žiadny projekt.</translation>
    </message>
</context>
<context>
    <name>bebal::ProjectFilesModel</name>
    <message>
        <location filename="../widgets/projectfilesmodel.cpp" line="137"/>
        <source>Experiments (%1)</source>
        <translation>Experimenty (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/projectfilesmodel.cpp" line="139"/>
        <source>Behaviours (%1)</source>
        <translation>Správania (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/projectfilesmodel.cpp" line="141"/>
        <source>Variables (%1)</source>
        <translation>Premenné (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/projectfilesmodel.cpp" line="143"/>
        <source>Worlds (%1)</source>
        <translation>Svety (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/projectfilesmodel.cpp" line="144"/>
        <source>Player configs (%1)</source>
        <translation>Konfigurácie Player (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/projectfilesmodel.cpp" line="177"/>
        <source>%1 (open)</source>
        <translation>%1 (otvorený)</translation>
    </message>
    <message>
        <location filename="../widgets/projectfilesmodel.cpp" line="206"/>
        <source>File</source>
        <translation>Súbor</translation>
    </message>
</context>
<context>
    <name>bebal::RecoveryStore</name>
    <message>
        <location filename="../app/studio/recoverystore.cpp" line="57"/>
        <source>cannot create the recovery folder &apos;%1&apos;</source>
        <translation>nedá sa vytvoriť priečinok na obnovu &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>bebal::RegistryTexts</name>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="5"/>
        <source>ring of 16 sonars at the Pioneer 2DX poses, 0–5 m</source>
        <translation>prstenec 16 sonarov v polohách robota Pioneer 2DX, 0–5 m</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="6"/>
        <source>minimum range of a transducer group compared with a threshold</source>
        <translation>najmenšia vzdialenosť skupiny meničov porovnaná s prahom</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="7"/>
        <source>direction</source>
        <translation>smer</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="8"/>
        <source>transducer group</source>
        <translation>skupina meničov</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="9"/>
        <source>comparison</source>
        <translation>porovnanie</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="10"/>
        <source>smaller or greater</source>
        <translation>menšia alebo väčšia</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="11"/>
        <source>range</source>
        <translation>vzdialenosť</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="12"/>
        <source>threshold</source>
        <translation>prah</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="13"/>
        <source>SICK-like laser scanner, 180°, 181 samples, 0–8 m; robots are bright returns</source>
        <translation>laserový skener podobný SICK, 180°, 181 vzoriek, 0–8 m; roboty dávajú jasný odraz</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="14"/>
        <source>minimum range of a scan sector compared with a threshold</source>
        <translation>najmenšia vzdialenosť v sektore skenu porovnaná s prahom</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="15"/>
        <source>scan sector</source>
        <translation>sektor skenu</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="16"/>
        <source>smaller or greater, all or robots only</source>
        <translation>menšia alebo väčšia, všetko alebo len roboty</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="17"/>
        <source>colour camera (Stage blobfinder), 60° field of view, 80×60 px, sees 0–8 m, occluded by walls and objects; blob ranges are metres from the camera to the blob&apos;s nearest visible point</source>
        <translation>farebná kamera (blobfinder zo Stage), zorné pole 60°, 80×60 px, vidí 0–8 m, zakrývajú ju steny a predmety; vzdialenosti škvŕn sú metre od kamery k najbližšiemu viditeľnému bodu škvrny</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="18"/>
        <source>sees a blob of any colour (thesis BlobSensor::eval with 0 arguments)</source>
        <translation>vidí škvrnu ľubovoľnej farby (BlobSensor::eval z práce s 0 argumentmi)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="19"/>
        <source>sees a blob of the colour</source>
        <translation>vidí škvrnu danej farby</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="20"/>
        <source>colour</source>
        <translation>farba</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="21"/>
        <source>0xRRGGBB or COLOR_*</source>
        <translation>0xRRGGBB alebo COLOR_*</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="22"/>
        <source>the nearest blob of the colour compared with a threshold</source>
        <translation>najbližšia škvrna danej farby porovnaná s prahom</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="23"/>
        <source>sees a blob of the colour that is not next to a blob of the other colour (e.g. a block not held by a robot)</source>
        <translation>vidí škvrnu danej farby, ktorá nie je vedľa škvrny druhej farby (napr. kocku, ktorú nedrží robot)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="24"/>
        <source>relation</source>
        <translation>vzťah</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="25"/>
        <source>BLOB_NOT_NEAR_COLOR</source>
        <translation>BLOB_NOT_NEAR_COLOR</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="26"/>
        <source>other colour</source>
        <translation>druhá farba</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="27"/>
        <source>two-paddle gripper at the front, with a break-beam</source>
        <translation>dvojčeľusťové chápadlo vpredu so svetelnou závorou</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="28"/>
        <source>tests the gripper&apos;s state</source>
        <translation>testuje stav chápadla</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="29"/>
        <source>state</source>
        <translation>stav</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="30"/>
        <source>what to test</source>
        <translation>čo testovať</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="31"/>
        <source>the differential drive</source>
        <translation>diferenciálny pohon</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="32"/>
        <source>tests the drive</source>
        <translation>testuje pohon</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="33"/>
        <source>the simulated world itself</source>
        <translation>samotný simulovaný svet</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="34"/>
        <source>simulated time compared with a threshold</source>
        <translation>simulovaný čas porovnaný s prahom</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="35"/>
        <source>query</source>
        <translation>dopyt</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="36"/>
        <source>SIM_TIME_GREATER_THAN</source>
        <translation>SIM_TIME_GREATER_THAN</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="37"/>
        <source>time</source>
        <translation>čas</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="38"/>
        <source>simulated seconds</source>
        <translation>simulované sekundy</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="39"/>
        <source>the robot is inside a zone</source>
        <translation>robot je vnútri zóny</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="40"/>
        <source>SIM_ROBOT_IN_ZONE</source>
        <translation>SIM_ROBOT_IN_ZONE</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="41"/>
        <source>zone</source>
        <translation>zóna</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="42"/>
        <source>a zone of the world</source>
        <translation>zóna sveta</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="43"/>
        <source>minimum over the two front transducers (±10°)</source>
        <translation>minimum z dvoch predných meničov (±10°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="44"/>
        <source>minimum over front-right (−30°, −50°)</source>
        <translation>minimum vpredu vpravo (−30°, −50°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="45"/>
        <source>minimum over right side (−90°)</source>
        <translation>minimum na pravej strane (−90°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="46"/>
        <source>minimum over rear-right (−130°, −150°)</source>
        <translation>minimum vzadu vpravo (−130°, −150°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="47"/>
        <source>minimum over the two rear transducers (±170°)</source>
        <translation>minimum z dvoch zadných meničov (±170°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="48"/>
        <source>minimum over rear-left (130°, 150°)</source>
        <translation>minimum vzadu vľavo (130°, 150°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="49"/>
        <source>minimum over left side (90°)</source>
        <translation>minimum na ľavej strane (90°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="50"/>
        <source>minimum over front-left (30°, 50°)</source>
        <translation>minimum vpredu vľavo (30°, 50°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="51"/>
        <source>minimum over all 16 transducers</source>
        <translation>minimum zo všetkých 16 meničov</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="52"/>
        <source>holds if the group&apos;s minimum range is below the threshold</source>
        <translation>platí, ak je najmenšia vzdialenosť skupiny pod prahom</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="53"/>
        <source>holds if the group&apos;s minimum range is above the threshold</source>
        <translation>platí, ak je najmenšia vzdialenosť skupiny nad prahom</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="54"/>
        <source>minimum over the middle 60° of the scan</source>
        <translation>minimum zo stredných 60° skenu</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="55"/>
        <source>minimum over the left 60°</source>
        <translation>minimum z ľavých 60°</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="56"/>
        <source>minimum over the right 60°</source>
        <translation>minimum z pravých 60°</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="57"/>
        <source>minimum over the whole 180° scan</source>
        <translation>minimum z celého skenu 180°</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="58"/>
        <source>holds if the sector&apos;s minimum range is below the threshold</source>
        <translation>platí, ak je najmenšia vzdialenosť v sektore pod prahom</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="59"/>
        <source>holds if the sector&apos;s minimum range is above the threshold</source>
        <translation>platí, ak je najmenšia vzdialenosť v sektore nad prahom</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="60"/>
        <source>holds if another robot (a bright return) is closer than the threshold</source>
        <translation>platí, ak je iný robot (jasný odraz) bližšie ako prah</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="61"/>
        <source>holds if no other robot is within the threshold</source>
        <translation>platí, ak v rámci prahu nie je žiadny iný robot</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="62"/>
        <source>holds if the nearest blob of the colour is closer than the threshold</source>
        <translation>platí, ak je najbližšia škvrna danej farby bližšie ako prah</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="63"/>
        <source>holds if a blob of the colour is seen and the nearest is farther than the threshold</source>
        <translation>platí, ak je vidieť škvrnu danej farby a najbližšia je ďalej ako prah</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="64"/>
        <source>holds if a blob of the first colour is seen with no blob of the second colour within 1 m of it</source>
        <translation>platí, ak je vidieť škvrnu prvej farby a do 1 m od nej nie je žiadna škvrna druhej farby</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="65"/>
        <source>holds if an object is grasped</source>
        <translation>platí, ak je uchopený predmet</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="66"/>
        <source>holds if no object is grasped</source>
        <translation>platí, ak nie je uchopený žiadny predmet</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="67"/>
        <source>holds if the paddles are open</source>
        <translation>platí, ak sú čeľuste otvorené</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="68"/>
        <source>holds if the paddles are closed</source>
        <translation>platí, ak sú čeľuste zatvorené</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="69"/>
        <source>holds if something is between the paddles</source>
        <translation>platí, ak je medzi čeľusťami niečo</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="70"/>
        <source>open the paddles (releases a held object in front)</source>
        <translation>otvoriť čeľuste (pustí držaný predmet pred robotom)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="71"/>
        <source>close the paddles (grasps an object between them)</source>
        <translation>zatvoriť čeľuste (uchopí predmet medzi nimi)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="72"/>
        <source>holds if the robot is commanded to move but does not</source>
        <translation>platí, ak má robot príkaz pohybovať sa, ale nepohybuje sa</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="73"/>
        <source>holds once the simulated time exceeds the given seconds</source>
        <translation>platí, keď simulovaný čas prekročí zadané sekundy</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="74"/>
        <source>holds while the robot&apos;s centre is inside the given zone</source>
        <translation>platí, kým je stred robota vnútri zadanej zóny</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="75"/>
        <source>X11 red</source>
        <translation>X11 červená</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="76"/>
        <source>X11 green</source>
        <translation>X11 zelená</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="77"/>
        <source>X11 blue</source>
        <translation>X11 modrá</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="78"/>
        <source>X11 yellow</source>
        <translation>X11 žltá</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="79"/>
        <source>X11 cyan</source>
        <translation>X11 azúrová</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="80"/>
        <source>X11 magenta</source>
        <translation>X11 purpurová</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="81"/>
        <source>X11 white</source>
        <translation>X11 biela</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="82"/>
        <source>X11 black</source>
        <translation>X11 čierna</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="83"/>
        <source>X11 orange</source>
        <translation>X11 oranžová</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="84"/>
        <source>X11 purple</source>
        <translation>X11 fialová</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="85"/>
        <source>X11 grey</source>
        <translation>X11 sivá</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="86"/>
        <source>X11 brown</source>
        <translation>X11 hnedá</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="87"/>
        <source>drive: the command persists until replaced</source>
        <translation>jazda: príkaz platí, kým ho nenahradí iný</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="88"/>
        <source>speed</source>
        <translation>rýchlosť</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="89"/>
        <source>forward speed, clamped to the robot&apos;s limit</source>
        <translation>rýchlosť vpred, obmedzená na maximum robota</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="90"/>
        <source>turn</source>
        <translation>otáčanie</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="91"/>
        <source>turn rate, positive = left (counter-clockwise)</source>
        <translation>rýchlosť otáčania, kladná = doľava (proti smeru hodinových ručičiek)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="92"/>
        <source>open or close the gripper</source>
        <translation>otvoriť alebo zatvoriť chápadlo</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="93"/>
        <source>command</source>
        <translation>príkaz</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="94"/>
        <source>GRIPPER_OPEN or GRIPPER_CLOSE</source>
        <translation>GRIPPER_OPEN alebo GRIPPER_CLOSE</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="95"/>
        <source>stand still</source>
        <translation>stáť na mieste</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="96"/>
        <source>stand still; arbitration is suspended for the duration, then the remaining calls run</source>
        <translation>stáť na mieste; arbitráž je počas tejto doby pozastavená, potom sa vykonajú zvyšné volania</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="97"/>
        <source>duration</source>
        <translation>trvanie</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="98"/>
        <source>like wait, for a uniformly random duration in [min, max]</source>
        <translation>ako wait, na rovnomerne náhodnú dobu v [min, max]</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="99"/>
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="100"/>
        <source>shortest wait</source>
        <translation>najkratšie čakanie</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="101"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="102"/>
        <source>longest wait</source>
        <translation>najdlhšie čakanie</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="103"/>
        <source>thesis §5.5: drive to the nearest green blob, speed (m/s) = 1000 × range (m) / VAR_APPROACH_BLOCK_SPEED_COEF, at most 1</source>
        <translation>práca §5.5: ísť k najbližšej zelenej škvrne, rýchlosť (m/s) = 1000 × vzdialenosť (m) / VAR_APPROACH_BLOCK_SPEED_COEF, najviac 1</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="104"/>
        <source>like approach_block, but skips green blobs next to either colour (held by a robot, already built in)</source>
        <translation>ako approach_block, ale vynechá zelené škvrny vedľa ktorejkoľvek z farieb (drží ich robot, už sú zabudované)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="105"/>
        <source>skip near</source>
        <translation>vynechať pri</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="106"/>
        <source>blocks next to this colour are left alone</source>
        <translation>kocky vedľa tejto farby zostanú nedotknuté</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="107"/>
        <source>and near</source>
        <translation>a pri</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="108"/>
        <source>blocks next to this colour are left alone too</source>
        <translation>aj kocky vedľa tejto farby zostanú nedotknuté</translation>
    </message>
</context>
<context>
    <name>bebal::RobotChecklist</name>
    <message>
        <location filename="../widgets/robotchecklist.cpp" line="19"/>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
</context>
<context>
    <name>bebal::RobotInspector</name>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="108"/>
        <source>The robot whose sensors are shown; click a robot in the world view to pick it</source>
        <translation>Robot, ktorého senzory sa zobrazujú; iného robota vyberiete kliknutím v zobrazení sveta</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="109"/>
        <source>Robot:</source>
        <translation>Robot:</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="124"/>
        <source>Behaviour:</source>
        <translation>Správanie:</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="125"/>
        <source>Pose:</source>
        <translation>Poloha:</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="126"/>
        <source>Motion:</source>
        <translation>Pohyb:</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="127"/>
        <source>Gripper:</source>
        <translation>Chápadlo:</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="128"/>
        <source>Travelled:</source>
        <translation>Prejdené:</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="132"/>
        <source>Beam</source>
        <translation>Lúč</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="132"/>
        <source>Direction</source>
        <translation>Smer</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="132"/>
        <location filename="../widgets/robotinspector.cpp" line="141"/>
        <source>Range</source>
        <translation>Vzdialenosť</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="133"/>
        <source>Sector</source>
        <translation>Sektor</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="133"/>
        <source>Minimum</source>
        <translation>Minimum</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="133"/>
        <source>At</source>
        <translation>Uhol</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="26"/>
        <location filename="../widgets/robotinspector.cpp" line="135"/>
        <source>front</source>
        <translation>vpredu</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="135"/>
        <source>left</source>
        <translation>vľavo</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="135"/>
        <source>right</source>
        <translation>vpravo</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="28"/>
        <location filename="../widgets/robotinspector.cpp" line="135"/>
        <source>all</source>
        <translation>všetky</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="27"/>
        <source>back</source>
        <translation>vzadu</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="141"/>
        <source>Colour</source>
        <translation>Farba</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="141"/>
        <source>Bearing</source>
        <translation>Azimut</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="141"/>
        <source>Area</source>
        <translation>Plocha</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="147"/>
        <source>Sonar</source>
        <translation>Sonar</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="148"/>
        <location filename="../widgets/robotinspector.cpp" line="330"/>
        <source>Laser</source>
        <translation>Laser</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="149"/>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="150"/>
        <source>Behaviour</source>
        <translation>Správanie</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="150"/>
        <source>Cycles</source>
        <translation>Cykly</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="150"/>
        <source>Share</source>
        <translation>Podiel</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="151"/>
        <source>How many control cycles each behaviour has had control of this robot so far (priority order)</source>
        <translation>Koľko riadiacich cyklov doteraz každé správanie riadilo tohto robota (v poradí priority)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="152"/>
        <source>Behaviours</source>
        <translation>Správania</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="168"/>
        <source>(none)</source>
        <translation>(žiadny)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="264"/>
        <source>click a robot in the world view</source>
        <translation>kliknite na robota v zobrazení sveta</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="287"/>
        <source>(none fired yet)</source>
        <translation>(zatiaľ sa žiadne nespustilo)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="287"/>
        <source>(uncontrolled)</source>
        <translation>(neriadený)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="288"/>
        <source>x %1 m, y %2 m, heading %3°</source>
        <translation>x %1 m, y %2 m, smer %3°</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="289"/>
        <source>%1 m/s (commanded %2 m/s, %3°/s)%4</source>
        <translation>%1 m/s (požadované %2 m/s, %3°/s)%4</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="291"/>
        <source> — stalled</source>
        <translation> — zaseknutý</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="293"/>
        <source>none</source>
        <translation>žiadne</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="295"/>
        <source>open</source>
        <translation>otvorené</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="295"/>
        <source>closed</source>
        <translation>zatvorené</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="297"/>
        <source>, holding &apos;%1&apos;</source>
        <translation>, drží &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="299"/>
        <source>, beam broken</source>
        <translation>, lúč prerušený</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="302"/>
        <source>%1 m, collisions: %2</source>
        <translation>%1 m, zrážky: %2</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="313"/>
        <source>%1 (max)</source>
        <translation>%1 (max)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="315"/>
        <source>Sonar (%1)</source>
        <translation>Sonar (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="315"/>
        <source>Sonar (none)</source>
        <translation>Sonar (žiadny)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="319"/>
        <source>no laser</source>
        <translation>bez lasera</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="330"/>
        <source>Laser (none)</source>
        <translation>Laser (žiadny)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="333"/>
        <source>This robot has no camera.</source>
        <translation>Tento robot nemá kameru.</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="334"/>
        <source>The camera has noise: its blobs are not listed, because computing them here would change the run.</source>
        <translation>Kamera má šum: jej bloby sa nezobrazujú, pretože ich výpočet tu by zmenil priebeh behu.</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="354"/>
        <source>Camera (none)</source>
        <translation>Kamera (žiadna)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="354"/>
        <source>Camera (%1)</source>
        <translation>Kamera (%1)</translation>
    </message>
</context>
<context>
    <name>bebal::ScreenshotRunner</name>
    <message>
        <location filename="../app/studio/screenshotrunner.cpp" line="26"/>
        <source>the simulation did not reach %1 s within %2 s of wall time</source>
        <translation>simulácia nedosiahla %1 s počas %2 s reálneho času</translation>
    </message>
    <message>
        <location filename="../app/studio/screenshotrunner.cpp" line="40"/>
        <source>the evolution failed: %1</source>
        <translation>evolúcia zlyhala: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/screenshotrunner.cpp" line="45"/>
        <source>cannot evolve for the screenshot: %1</source>
        <translation>evolúcia pre snímku obrazovky sa nedá spustiť: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/screenshotrunner.cpp" line="89"/>
        <source>nothing to grab: the window asked for could not be made (see the messages above)</source>
        <translation>nie je čo zachytiť: požadované okno sa nepodarilo vytvoriť (pozri správy vyššie)</translation>
    </message>
    <message>
        <location filename="../app/studio/screenshotrunner.cpp" line="99"/>
        <source>cannot write the screenshot &apos;%1&apos;</source>
        <translation>snímku obrazovky &apos;%1&apos; sa nedá zapísať</translation>
    </message>
    <message>
        <location filename="../app/studio/screenshotrunner.cpp" line="102"/>
        <source>screenshot of %1 s written to %2 (%3 x %4)</source>
        <translation>snímka obrazovky v čase %1 s zapísaná do %2 (%3 x %4)</translation>
    </message>
</context>
<context>
    <name>bebal::SimControls</name>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="25"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="49"/>
        <source>Simulation</source>
        <translation>Simulácia</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="52"/>
        <location filename="../widgets/simcontrols.cpp" line="158"/>
        <source>&amp;Play</source>
        <translation>&amp;Spustiť</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="54"/>
        <location filename="../widgets/simcontrols.cpp" line="159"/>
        <source>Play (F5)</source>
        <translation>Spustiť (F5)</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="55"/>
        <source>&amp;Step</source>
        <translation>&amp;Krok</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="57"/>
        <source>Pause and advance one control cycle (F6)</source>
        <translation>Pozastaviť a posunúť o jeden riadiaci cyklus (F6)</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="58"/>
        <source>&amp;Reset</source>
        <translation>&amp;Resetovať</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="60"/>
        <source>Start the trial again at time 0 (Shift+F5)</source>
        <translation>Spustiť pokus znova od času 0 (Shift+F5)</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="62"/>
        <source>S&amp;lower</source>
        <translation>Po&amp;malšie</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="64"/>
        <source>&amp;Faster</source>
        <translation>Rý&amp;chlejšie</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="66"/>
        <source> Speed </source>
        <translation> Rýchlosť </translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="72"/>
        <source>Simulation speed: multiples of real time (the world&apos;s interval_real per step), or as fast as possible (Ctrl+[ slower, Ctrl+] faster)</source>
        <translation>Rýchlosť simulácie: násobky reálneho času (interval_real sveta na krok) alebo čo najrýchlejšie (Ctrl+[ pomalšie, Ctrl+] rýchlejšie)</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="80"/>
        <source>Simulated time</source>
        <translation>Simulovaný čas</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="84"/>
        <source>Measured simulated seconds per wall-clock second</source>
        <translation>Namerané simulované sekundy za sekundu reálneho času</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="158"/>
        <source>&amp;Pause</source>
        <translation>&amp;Pozastaviť</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="159"/>
        <source>Pause (F5)</source>
        <translation>Pozastaviť (F5)</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="170"/>
        <source>trial over</source>
        <translation>pokus skončil</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="172"/>
        <source>paused</source>
        <translation>pozastavené</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="174"/>
        <source>running</source>
        <translation>beží</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="176"/>
        <source>%1× real time</source>
        <translation>%1× reálny čas</translation>
    </message>
</context>
<context>
    <name>bebal::SymbolCatalog</name>
    <message>
        <location filename="../widgets/symbolcatalog.cpp" line="182"/>
        <source>%1 (no constraints)</source>
        <translation>%1 (bez obmedzení)</translation>
    </message>
</context>
<context>
    <name>bebal::TimelinePanel</name>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="19"/>
        <source>Zoom In</source>
        <translation>Priblížiť</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="20"/>
        <source>Zoom in on the timeline (Ctrl+wheel over it zooms around the mouse)</source>
        <translation>Priblížiť časovú os (Ctrl+koliesko nad ňou približuje okolo myši)</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="21"/>
        <source>Zoom Out</source>
        <translation>Oddialiť</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="22"/>
        <source>Zoom out of the timeline</source>
        <translation>Oddialiť časovú os</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="23"/>
        <source>Whole Trial</source>
        <translation>Celý pokus</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="24"/>
        <source>Fit the whole trial so far into the width, and keep it fitted while it grows</source>
        <translation>Zobraziť celý doterajší pokus na šírku a udržiavať ho tak, kým rastie</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="25"/>
        <source>Follow</source>
        <translation>Sledovať</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="28"/>
        <source>Keep the cursor (the moment the world view shows) in sight while the trial plays</source>
        <translation>Udržiavať kurzor (okamih, ktorý ukazuje pohľad na svet) v zábere, kým pokus beží</translation>
    </message>
</context>
<context>
    <name>bebal::TimelineView</name>
    <message>
        <location filename="../widgets/timelineview.cpp" line="311"/>
        <source>%1, cycle %2 (%3–%4 s)</source>
        <translation>%1, cyklus %2 (%3–%4 s)</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="314"/>
        <source>No behaviour had control: no candidate&apos;s conditions held.</source>
        <translation>Žiadne správanie neriadilo: podmienky žiadneho kandidáta neplatili.</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="315"/>
        <source>No behaviour had control (the robot has finished, or no controller drives it).</source>
        <translation>Žiadne správanie neriadilo (robot skončil alebo ho neriadi žiadny ovládač).</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="317"/>
        <source>Behaviour: %1 — it fired: its conditions held:</source>
        <translation>Správanie: %1 — spustilo sa: jeho podmienky platili:</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="322"/>
        <source>  (the conditions of %1, of higher priority, did not hold)</source>
        <translation>  (podmienky %1 s vyššou prioritou neplatili)</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="324"/>
        <source>Behaviour: %1 — it kept control from an earlier cycle (a wait, or custom code still running); its conditions were not checked.</source>
        <translation>Správanie: %1 — riadilo ďalej z predchádzajúceho cyklu (čakanie alebo ešte bežiaci vlastný kód); jeho podmienky sa nekontrolovali.</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="327"/>
        <source>This stretch: %1–%2 s, cycles %3–%4.</source>
        <translation>Tento úsek: %1–%2 s, cykly %3–%4.</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="331"/>
        <source>Click to show the trial at this moment.</source>
        <translation>Kliknutím zobrazíte pokus v tomto okamihu.</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="357"/>
        <source>Play the trial: each robot&apos;s behaviours appear here, cycle by cycle.</source>
        <translation>Spustite pokus: správania každého robota sa tu zobrazia cyklus po cykle.</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="390"/>
        <location filename="../widgets/timelineview.cpp" line="395"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
</context>
<context>
    <name>bebal::TrialStatus</name>
    <message>
        <location filename="../widgets/trialstatus.cpp" line="25"/>
        <source>%1 s · blocks delivered: %2 · collisions: %3</source>
        <translation>%1 s · doručené kocky: %2 · zrážky: %3</translation>
    </message>
    <message>
        <location filename="../widgets/trialstatus.cpp" line="30"/>
        <source> · fitness: %1</source>
        <translation> · fitness: %1</translation>
    </message>
    <message>
        <location filename="../widgets/trialstatus.cpp" line="41"/>
        <source>Simulated time, blocks delivered (NR_OF_BLOCKS_DROPPED), collisions (COLLISIONS) and what FITNESS %1 gives for the trial so far: the evolution&apos;s score if the trial ended now. Distance travelled: %2 m.</source>
        <translation>Simulovaný čas, doručené kocky (NR_OF_BLOCKS_DROPPED), zrážky (COLLISIONS) a hodnota FITNESS %1 pre doterajší pokus: skóre evolúcie, keby pokus skončil teraz. Prejdená vzdialenosť: %2 m.</translation>
    </message>
    <message>
        <location filename="../widgets/trialstatus.cpp" line="45"/>
        <source>Simulated time, blocks delivered (NR_OF_BLOCKS_DROPPED) and collisions (COLLISIONS); the project has no experiment FITNESS to show. Distance travelled: %1 m.</source>
        <translation>Simulovaný čas, doručené kocky (NR_OF_BLOCKS_DROPPED) a zrážky (COLLISIONS); projekt nemá FITNESS experimentu na zobrazenie. Prejdená vzdialenosť: %1 m.</translation>
    </message>
</context>
<context>
    <name>bebal::TrialVideo</name>
    <message>
        <location filename="../widgets/trialvideo.cpp" line="32"/>
        <source>nothing to film: no trial is loaded</source>
        <translation>nie je čo natočiť: nie je načítaný žiadny pokus</translation>
    </message>
    <message>
        <location filename="../widgets/trialvideo.cpp" line="34"/>
        <source>the speed must be more than 0 and at most 1000 simulated seconds per video second, not %1</source>
        <translation>rýchlosť musí byť väčšia ako 0 a najviac 1000 simulovaných sekúnd za sekundu videa, nie %1</translation>
    </message>
    <message>
        <location filename="../widgets/trialvideo.cpp" line="37"/>
        <source>say how many simulated seconds to film: the trial has no time limit (MAX_SIM_TIME or --time)</source>
        <translation>zadajte, koľko simulovaných sekúnd natočiť: pokus nemá časový limit (MAX_SIM_TIME alebo --time)</translation>
    </message>
    <message>
        <location filename="../widgets/trialvideo.cpp" line="92"/>
        <source>the controller failed at %1 s: %2</source>
        <translation>riadiaci systém zlyhal v čase %1 s: %2</translation>
    </message>
    <message>
        <location filename="../widgets/trialvideo.cpp" line="108"/>
        <source>%1 s · blocks delivered: %2 · collisions: %3</source>
        <translation>%1 s · doručené kocky: %2 · zrážky: %3</translation>
    </message>
    <message>
        <location filename="../widgets/trialvideo.cpp" line="123"/>
        <source>cancelled after %1 of %2 frames; %3 was removed</source>
        <translation>zrušené po %1 z %2 snímok; súbor %3 bol odstránený</translation>
    </message>
</context>
<context>
    <name>bebal::VariableTable</name>
    <message>
        <location filename="../widgets/variabletable.cpp" line="24"/>
        <source>Filter variables…</source>
        <translation>Filtrovať premenné…</translation>
    </message>
</context>
<context>
    <name>bebal::VariableTableModel</name>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="71"/>
        <source>%1 of &apos;%2&apos; must be a number, not &apos;%3&apos;</source>
        <translation>%1 premennej &apos;%2&apos; musí byť číslo, nie &apos;%3&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="75"/>
        <source>%1 of &apos;%2&apos; must be a finite number, not &apos;%3&apos;</source>
        <translation>%1 premennej &apos;%2&apos; musí byť konečné číslo, nie &apos;%3&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="85"/>
        <source>the value</source>
        <translation>hodnota</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="89"/>
        <source>the value %1 of &apos;%2&apos; is outside its gene range [%3, %4]; widen the range first</source>
        <translation>hodnota %1 premennej &apos;%2&apos; je mimo rozsahu jej génu [%3, %4]; najprv rozsah rozšírte</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="114"/>
        <source>open an experiment (.exp) to make &apos;%1&apos; a gene</source>
        <translation>ak chcete z &apos;%1&apos; urobiť gén, otvorte experiment (.exp)</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="129"/>
        <source>make &apos;%1&apos; a gene before setting its range</source>
        <translation>pred nastavením rozsahu urobte z &apos;%1&apos; gén</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="133"/>
        <source>the min</source>
        <translation>minimum</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="133"/>
        <source>the max</source>
        <translation>maximum</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="140"/>
        <source>the min %1 of &apos;%2&apos; is above its value %3; a gene&apos;s range must contain its value</source>
        <translation>minimum %1 premennej &apos;%2&apos; je nad jej hodnotou %3; rozsah génu musí obsahovať jeho hodnotu</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="147"/>
        <source>the max %1 of &apos;%2&apos; is below its value %3; a gene&apos;s range must contain its value</source>
        <translation>maximum %1 premennej &apos;%2&apos; je pod jej hodnotou %3; rozsah génu musí obsahovať jeho hodnotu</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="263"/>
        <source>Open an experiment (.exp) to choose genes.</source>
        <translation>Gény vyberiete po otvorení experimentu (.exp).</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="265"/>
        <source>Genes are evolved by the genetic algorithm within [min, max].</source>
        <translation>Genetický algoritmus vyvíja gény v rozsahu [min, max].</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="267"/>
        <source>Make the variable a gene to set its range.</source>
        <translation>Ak chcete nastaviť rozsah, urobte z premennej gén.</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="300"/>
        <source>Name</source>
        <translation>Názov</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="302"/>
        <source>Value</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="304"/>
        <source>Gene</source>
        <translation>Gén</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="306"/>
        <source>Min</source>
        <translation>Min</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="308"/>
        <source>Max</source>
        <translation>Max</translation>
    </message>
</context>
<context>
    <name>bebal::VideoExportDialog</name>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="26"/>
        <source>Trails</source>
        <translation>Stopy</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="27"/>
        <source>Sonar and laser rays</source>
        <translation>Lúče sonaru a lasera</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="28"/>
        <source>Export</source>
        <translation>Exportovať</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="28"/>
        <source>Cancel</source>
        <translation>Zrušiť</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="31"/>
        <location filename="../widgets/videoexportdialog.cpp" line="188"/>
        <source>Export Video</source>
        <translation>Exportovať video</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="36"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="44"/>
        <source> frames/s</source>
        <translation> snímok/s</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="47"/>
        <source> × real time</source>
        <translation> × reálny čas</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="48"/>
        <source>Simulated seconds per second of video</source>
        <translation>Simulované sekundy za sekundu videa</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="52"/>
        <source> s simulated</source>
        <translation> s simulovaného času</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="60"/>
        <source>.mp4 is written with H.264 (avc1) or MPEG-4 (mp4v), .avi with Motion JPEG (MJPG) or Xvid: the first this machine&apos;s OpenCV can encode.</source>
        <translation>.mp4 sa zapisuje kodekom H.264 (avc1) alebo MPEG-4 (mp4v), .avi kodekom Motion JPEG (MJPG) alebo Xvid: použije sa prvý, ktorý dokáže zakódovať OpenCV na tomto počítači.</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="63"/>
        <source>Browse…</source>
        <translation>Prehľadávať…</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="73"/>
        <source>File:</source>
        <translation>Súbor:</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="74"/>
        <source>Size:</source>
        <translation>Veľkosť:</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="75"/>
        <source>Frame rate:</source>
        <translation>Snímková frekvencia:</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="76"/>
        <source>Speed:</source>
        <translation>Rýchlosť:</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="77"/>
        <source>Length:</source>
        <translation>Dĺžka:</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="136"/>
        <source>the width and height must be even numbers of pixels (the encoders need them so)</source>
        <translation>šírka a výška musia byť párne počty pixelov (kodéry to vyžadujú)</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="143"/>
        <source>rendering %1 frames to %2 …</source>
        <translation>vykresľuje sa %1 snímok do %2 …</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="179"/>
        <source>cancelling …</source>
        <translation>ruší sa …</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="187"/>
        <source>AVI videos (*.avi)</source>
        <translation>Videá AVI (*.avi)</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="187"/>
        <source>MP4 videos (*.mp4)</source>
        <translation>Videá MP4 (*.mp4)</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="188"/>
        <source>MP4 videos (*.mp4);;AVI videos (*.avi)</source>
        <translation>Videá MP4 (*.mp4);;Videá AVI (*.avi)</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="205"/>
        <source>wrote %1: %2 frames of %3 × %4 at %5 frames/s, codec %6, %7 s simulated</source>
        <translation>zapísané %1: %2 snímok s rozmermi %3 × %4 pri %5 snímok/s, kodek %6, %7 s simulovaného času</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="223"/>
        <source>Stop</source>
        <translation>Zastaviť</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="223"/>
        <source>Close</source>
        <translation>Zavrieť</translation>
    </message>
</context>
<context>
    <name>bebal::WatchPanel</name>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="23"/>
        <source>A metric, the fitness so far, a variable, or a reading of the selected robot</source>
        <translation>Metrika, doterajšia fitness, premenná alebo údaj vybraného robota</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="24"/>
        <source>Watch</source>
        <translation>Sledovať</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="25"/>
        <source>Plot the chosen quantity over simulated time (at most %1 at once)</source>
        <translation>Vykresliť zvolenú veličinu v simulovanom čase (najviac %1 naraz)</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="26"/>
        <source>Clear</source>
        <translation>Vymazať</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="27"/>
        <source>Remove every watch</source>
        <translation>Odstrániť všetky sledované veličiny</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="36"/>
        <source>simulated time [s]</source>
        <translation>simulovaný čas [s]</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="86"/>
        <source>fitness so far</source>
        <translation>doterajšia fitness</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="91"/>
        <source>%1: speed [m/s]</source>
        <translation>%1: rýchlosť [m/s]</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="92"/>
        <source>%1: distance travelled [m]</source>
        <translation>%1: prejdená vzdialenosť [m]</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="93"/>
        <source>%1: collisions</source>
        <translation>%1: zrážky</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="95"/>
        <source>%1: sonar beam %2 [m]</source>
        <translation>%1: lúč sonaru %2 [m]</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="97"/>
        <source>front</source>
        <translation>vpredu</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="97"/>
        <source>left</source>
        <translation>vľavo</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="97"/>
        <source>right</source>
        <translation>vpravo</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="97"/>
        <source>all</source>
        <translation>všetky</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="99"/>
        <source>%1: laser minimum, %2 [m]</source>
        <translation>%1: minimum lasera, %2 [m]</translation>
    </message>
</context>
<context>
    <name>bebal::WorldPainter</name>
    <message>
        <location filename="../widgets/worldpainter.cpp" line="197"/>
        <source>No world loaded
Open an experiment folder, .exp, .xml, .world or .cfg file (Ctrl+O)</source>
        <translation>Nie je načítaný žiadny svet
Otvorte priečinok experimentu alebo súbor .exp, .xml, .world či .cfg (Ctrl+O)</translation>
    </message>
    <message>
        <location filename="../widgets/worldpainter.cpp" line="519"/>
        <source>(idle)</source>
        <translation>(nečinný)</translation>
    </message>
    <message>
        <location filename="../widgets/worldpainter.cpp" line="520"/>
        <source>%1 (uncontrolled)</source>
        <translation>%1 (neriadený)</translation>
    </message>
    <message>
        <location filename="../widgets/worldpainter.cpp" line="592"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location filename="../widgets/worldpainter.cpp" line="592"/>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
</context>
<context>
    <name>bebal::WorldView</name>
    <message>
        <location filename="../widgets/worldview.cpp" line="47"/>
        <source>World view</source>
        <translation>Zobrazenie sveta</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="63"/>
        <source>&amp;Trails</source>
        <translation>&amp;Stopy</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="63"/>
        <source>Show the robots&apos; trails</source>
        <translation>Zobraziť stopy robotov</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="67"/>
        <source>Sensor &amp;rays</source>
        <translation>&amp;Lúče senzorov</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="67"/>
        <source>Show sonar and laser rays</source>
        <translation>Zobraziť lúče sonaru a lasera</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="71"/>
        <source>&amp;Follow robot</source>
        <translation>Sledovať &amp;robota</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="71"/>
        <source>Keep the selected robot in the centre</source>
        <translation>Udržiavať vybraného robota v strede</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="74"/>
        <source>Zoom &amp;in</source>
        <translation>Pr&amp;iblížiť</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="74"/>
        <source>Zoom in</source>
        <translation>Priblížiť</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="77"/>
        <source>Zoom &amp;out</source>
        <translation>&amp;Oddialiť</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="77"/>
        <source>Zoom out</source>
        <translation>Oddialiť</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="80"/>
        <source>&amp;Whole world</source>
        <translation>&amp;Celý svet</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="80"/>
        <source>Show the world file&apos;s initial view</source>
        <translation>Zobraziť počiatočný pohľad zo súboru sveta</translation>
    </message>
</context>
<context>
    <name>bebal::XmlSourceView</name>
    <message>
        <location filename="../widgets/xmlsourceview.cpp" line="85"/>
        <location filename="../widgets/xmlsourceview.cpp" line="141"/>
        <source>Editing: the text is applied when you pause typing.</source>
        <translation>Úpravy: text sa použije, keď prestanete písať.</translation>
    </message>
    <message>
        <location filename="../widgets/xmlsourceview.cpp" line="130"/>
        <source>line %1, column %2: %3</source>
        <translation>riadok %1, stĺpec %2: %3</translation>
    </message>
    <message>
        <location filename="../widgets/xmlsourceview.cpp" line="139"/>
        <source>The XML does not parse; the behaviours keep their last valid state until it does.</source>
        <translation>XML sa nedá spracovať; správania si ponechajú posledný platný stav, kým sa to nezmení.</translation>
    </message>
</context>
<context>
    <name>bebal::XmlTextEdit</name>
    <message>
        <location filename="../widgets/xmltextedit.cpp" line="115"/>
        <source>warning: %1</source>
        <translation>varovanie: %1</translation>
    </message>
</context>
</TS>
