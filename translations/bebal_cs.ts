<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="cs_CZ">
<context>
    <name>BehaviourEdits</name>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="55"/>
        <source>%1 cannot be empty</source>
        <translation>chybí %1</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="64"/>
        <source>&apos;%1&apos; contains a character that XML cannot store (U+%2); remove it</source>
        <translation>&apos;%1&apos; obsahuje znak, který XML nedokáže uložit (U+%2); odstraňte jej</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="98"/>
        <source>select a behaviour to add the condition to</source>
        <translation>vyberte chování, ke kterému se má podmínka přidat</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="101"/>
        <source>unknown sensor &apos;%1&apos;%2</source>
        <translation>neznámý senzor &apos;%1&apos;%2</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="114"/>
        <source>select a behaviour to add the call to</source>
        <translation>vyberte chování, ke kterému se má volání přidat</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="120"/>
        <source>unknown behaviour &apos;%1&apos;%2</source>
        <translation>neznámé chování &apos;%1&apos;%2</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="134"/>
        <source>select a condition or a call to add a value to</source>
        <translation>vyberte podmínku nebo volání, ke kterému se má hodnota přidat</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="177"/>
        <source>a value</source>
        <translation>hodnota</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="224"/>
        <source>Duplicate behaviour &apos;%1&apos;</source>
        <translation>Duplikovat chování &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="229"/>
        <source>Duplicate condition &apos;%1&apos;</source>
        <translation>Duplikovat podmínku &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="235"/>
        <source>Duplicate call &apos;%1&apos;</source>
        <translation>Duplikovat volání &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="242"/>
        <source>Duplicate constraint &apos;%1&apos;</source>
        <translation>Duplikovat omezení &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="252"/>
        <source>Duplicate argument &apos;%1&apos;</source>
        <translation>Duplikovat argument &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="286"/>
        <source>select a constraint, an argument, a condition or a call to put &apos;%1&apos; in</source>
        <translation>vyberte omezení, argument, podmínku nebo volání, kam se má &apos;%1&apos; vložit</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="324"/>
        <source>Rename behaviour &apos;%1&apos; to &apos;%2&apos;</source>
        <translation>Přejmenovat chování &apos;%1&apos; na &apos;%2&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="341"/>
        <source>a behaviour name</source>
        <translation>název chování</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="344"/>
        <source>a sensor name</source>
        <translation>název senzoru</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="347"/>
        <source>the called behaviour</source>
        <translation>volané chování</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="350"/>
        <source>a value (a number, a variable or a constant)</source>
        <translation>hodnota (číslo, proměnná nebo konstanta)</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="396"/>
        <source>a type</source>
        <translation>typ</translation>
    </message>
    <message>
        <location filename="../widgets/behaviouredits.cpp" line="414"/>
        <source>a weight is a number of at least 0 or a variable name, not &apos;%1&apos;</source>
        <translation>váha je číslo nejméně 0 nebo název proměnné, ne &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>ControllerTexts</name>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="12"/>
        <source>Wander and avoid</source>
        <translation>Bloudění a vyhýbání se</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="14"/>
        <source>Empty</source>
        <translation>Prázdný</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="21"/>
        <source>One behaviour, drive, that moves with VAR_SPEED and VAR_TURN. Both are 0, so the robots stand still until you change them or add behaviours above it.</source>
        <translation>Jedno chování, drive, které se pohybuje rychlostí VAR_SPEED a otáčí rychlostí VAR_TURN. Obě jsou 0, takže roboti stojí, dokud je nezměníte nebo nad něj nepřidáte další chování.</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="27"/>
        <source>Drives straight on and turns away from obstacles in front and to either side, seen with the laser.</source>
        <translation>Jede rovně a uhne před překážkami vpředu a po obou stranách, které vidí laserem.</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="29"/>
        <source>Drives straight on and turns away from obstacles in front and to either side, seen with the sonar ring.</source>
        <translation>Jede rovně a uhne před překážkami vpředu a po obou stranách, které vidí prstencem sonarů.</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="30"/>
        <source>These robots share no sonar or laser, so they cannot see obstacles: they drive in wide circles and back off turning when their motor stalls.</source>
        <translation>Tito roboti nemají společný sonar ani laser, takže překážky nevidí: jezdí v širokých kruzích, a když se jim zablokuje motor, couvnou s otočením.</translation>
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
        <translation>chapadlo</translation>
    </message>
    <message>
        <location filename="../widgets/controllertexts.cpp" line="45"/>
        <source>no sensors</source>
        <translation>bez senzorů</translation>
    </message>
</context>
<context>
    <name>EditCommandText</name>
    <message>
        <location filename="../widgets/editcommands.cpp" line="22"/>
        <source>Add behaviour &apos;%1&apos;</source>
        <translation>Přidat chování &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="40"/>
        <source>Remove behaviour &apos;%1&apos;</source>
        <translation>Odstranit chování &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="58"/>
        <source>Raise priority of &apos;%1&apos;</source>
        <translation>Zvýšit prioritu &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="58"/>
        <source>Lower priority of &apos;%1&apos;</source>
        <translation>Snížit prioritu &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="77"/>
        <source>Add condition &apos;%1&apos;</source>
        <translation>Přidat podmínku &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="96"/>
        <source>Remove condition &apos;%1&apos;</source>
        <translation>Odstranit podmínku &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="113"/>
        <source>Add constraint &apos;%1&apos;</source>
        <translation>Přidat omezení &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="129"/>
        <source>Remove constraint &apos;%1&apos;</source>
        <translation>Odstranit omezení &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="148"/>
        <source>Add call &apos;%1&apos;</source>
        <translation>Přidat volání &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="167"/>
        <source>Remove call &apos;%1&apos;</source>
        <translation>Odstranit volání &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="184"/>
        <source>Add argument &apos;%1&apos;</source>
        <translation>Přidat argument &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="200"/>
        <source>Remove argument &apos;%1&apos;</source>
        <translation>Odstranit argument &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="219"/>
        <source>Set value &apos;%1&apos;</source>
        <translation>Nastavit hodnotu &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="240"/>
        <source>Rename behaviour to &apos;%1&apos;</source>
        <translation>Přejmenovat chování na &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="243"/>
        <source>Make behaviour &apos;%1&apos; a procedure</source>
        <translation>Změnit chování &apos;%1&apos; na proceduru</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="244"/>
        <source>Set type of &apos;%1&apos; to &apos;%2&apos;</source>
        <translation>Nastavit typ &apos;%1&apos; na &apos;%2&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="248"/>
        <source>Set sensor to &apos;%1&apos;</source>
        <translation>Nastavit senzor na &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="251"/>
        <source>Call &apos;%1&apos;</source>
        <translation>Volat &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="254"/>
        <source>Negate condition</source>
        <translation>Negovat podmínku</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="254"/>
        <source>Remove negation</source>
        <translation>Odstranit negaci</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="257"/>
        <source>Set weight of &apos;%1&apos; to %2</source>
        <translation>Nastavit váhu &apos;%1&apos; na %2</translation>
    </message>
    <message>
        <location filename="../widgets/editcommands.cpp" line="278"/>
        <source>Edit XML</source>
        <translation>Upravit XML</translation>
    </message>
</context>
<context>
    <name>ItemText</name>
    <message>
        <location filename="../widgets/itemtext.cpp" line="56"/>
        <source>not %1</source>
        <translation>ne %1</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="76"/>
        <source>custom procedure</source>
        <translation>vlastní procedura</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="76"/>
        <source>procedure</source>
        <translation>procedura</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="86"/>
        <source>custom, priority %1</source>
        <translation>vlastní, priorita %1</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="86"/>
        <source>priority %1</source>
        <translation>priorita %1</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="89"/>
        <source>negated condition</source>
        <translation>negovaná podmínka</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="89"/>
        <source>condition</source>
        <translation>podmínka</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="91"/>
        <source>call</source>
        <translation>volání</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="97"/>
        <source>constraint %1</source>
        <translation>omezení %1</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="98"/>
        <source>argument %1</source>
        <translation>argument %1</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="111"/>
        <source>fires when all its conditions hold and no behaviour above it fires</source>
        <translation>spustí se, když platí všechny jeho podmínky a nespustí se žádné chování nad ním</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="112"/>
        <source>a procedure: runs its calls when another behaviour calls it</source>
        <translation>procedura: provede svá volání, když ji zavolá jiné chování</translation>
    </message>
    <message>
        <location filename="../widgets/itemtext.cpp" line="120"/>
        <source>runs the behaviour &apos;%1&apos; of this document</source>
        <translation>spustí chování &apos;%1&apos; tohoto dokumentu</translation>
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
        <translation>vlastní, váha %1</translation>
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
        <translation>nelze číst &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="152"/>
        <source>cannot write &apos;%1&apos;: a folder of that name is in the way</source>
        <translation>nelze zapsat &apos;%1&apos;: překáží složka s tímto názvem</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="165"/>
        <source>cannot write &apos;%1&apos;: cannot create the folder &apos;%2&apos;</source>
        <translation>nelze zapsat &apos;%1&apos;: složku &apos;%2&apos; nelze vytvořit</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="181"/>
        <source>cannot write &apos;%1&apos;: it cannot be replaced</source>
        <translation>nelze zapsat &apos;%1&apos;: soubor nelze nahradit</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="187"/>
        <source>cannot write &apos;%1&apos;: the new file cannot be moved into place</source>
        <translation>nelze zapsat &apos;%1&apos;: nový soubor nelze přesunout na místo</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="201"/>
        <source>cannot copy the world: %1</source>
        <translation>svět nelze zkopírovat: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="216"/>
        <source>&apos;%1&apos; and &apos;%2&apos; would both be copied to &apos;%3&apos;</source>
        <translation>&apos;%1&apos; i &apos;%2&apos; by se zkopírovaly do &apos;%3&apos;</translation>
    </message>
    <message>
        <location filename="../app/studio/projectcopy.cpp" line="249"/>
        <source>&apos;%1&apos; names &apos;%2&apos;, which does not exist</source>
        <translation>&apos;%1&apos; odkazuje na &apos;%2&apos;, který neexistuje</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="75"/>
        <source>Bebal projects (*.exp *.xml *.var *.world *.cfg);;Experiments (*.exp);;Behaviours (*.xml);;Variables (*.var);;Stage worlds (*.world);;Player configs (*.cfg);;All files (*)</source>
        <translation>Projekty Bebal (*.exp *.xml *.var *.world *.cfg);;Experimenty (*.exp);;Chování (*.xml);;Proměnné (*.var);;Světy Stage (*.world);;Konfigurace Player (*.cfg);;Všechny soubory (*)</translation>
    </message>
</context>
<context>
    <name>VariableCommandText</name>
    <message>
        <location filename="../widgets/variablecommands.cpp" line="22"/>
        <source>Set %1 to %2</source>
        <translation>Nastavit %1 na %2</translation>
    </message>
    <message>
        <location filename="../widgets/variablecommands.cpp" line="39"/>
        <source>Make %1 a gene</source>
        <translation>Udělat z %1 gen</translation>
    </message>
    <message>
        <location filename="../widgets/variablecommands.cpp" line="39"/>
        <source>Make %1 no gene</source>
        <translation>Zrušit gen %1</translation>
    </message>
    <message>
        <location filename="../widgets/variablecommands.cpp" line="56"/>
        <source>Set range of %1 to [%2, %3]</source>
        <translation>Nastavit rozsah %1 na [%2, %3]</translation>
    </message>
</context>
<context>
    <name>bebal::Autosave</name>
    <message>
        <location filename="../app/studio/autosave.cpp" line="79"/>
        <source>autosave failed: %1</source>
        <translation>automatické ukládání selhalo: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="109"/>
        <source>Recover Unsaved Changes</source>
        <translation>Obnovit neuložené změny</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="110"/>
        <source>Bebal Studio did not close cleanly. Restore the unsaved changes to %1?</source>
        <translation>Bebal Studio nebylo řádně ukončeno. Obnovit neuložené změny v %1?</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="114"/>
        <source>behaviours</source>
        <translation>chování</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="116"/>
        <source>variables</source>
        <translation>proměnné</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="118"/>
        <source>experiment settings</source>
        <translation>nastavení experimentu</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/autosave.cpp" line="120"/>
        <source>poses of %n body(s)</source>
        <translation>
            <numerusform>polohy %n tělesa</numerusform>
            <numerusform>polohy %n těles</numerusform>
            <numerusform>polohy %n těles</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="121"/>
        <source>Autosaved %1: %2.</source>
        <translation>Automaticky uloženo %1: %2.</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="123"/>
        <source>Restore</source>
        <translation>Obnovit</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="124"/>
        <source>Discard</source>
        <translation>Zahodit</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="125"/>
        <source>Not Now</source>
        <translation>Teď ne</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="145"/>
        <source>discarded the autosaved changes of %1: its files were saved after them</source>
        <translation>automaticky uložené změny %1 byly zahozeny: jeho soubory byly uloženy později</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="153"/>
        <source>discarded the autosaved changes of %1</source>
        <translation>automaticky uložené změny %1 byly zahozeny</translation>
    </message>
    <message>
        <location filename="../app/studio/autosave.cpp" line="157"/>
        <source>kept the autosaved changes of %1 in %2; autosave is off for it until they are restored (open the project again) or discarded</source>
        <translation>automaticky uložené změny %1 zůstaly v %2; automatické ukládání je pro něj vypnuto, dokud je neobnovíte (otevřete projekt znovu) nebo nezahodíte</translation>
    </message>
</context>
<context>
    <name>bebal::BehaviourEditor</name>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="34"/>
        <source>Behaviour editing</source>
        <translation>Úpravy chování</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="53"/>
        <source>Filter palette…</source>
        <translation>Filtrovat paletu…</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="62"/>
        <source>Location</source>
        <translation>Místo</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="62"/>
        <source>Message</source>
        <translation>Zpráva</translation>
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
        <translation>Přidat chování</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="157"/>
        <source>Add a behaviour after the selected one</source>
        <translation>Přidat chování za vybrané</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="158"/>
        <source>Add Value</source>
        <translation>Přidat hodnotu</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="158"/>
        <source>Add a constraint or an argument to the selected condition or call</source>
        <translation>Přidat omezení nebo argument k vybrané podmínce nebo volání</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="159"/>
        <source>Duplicate</source>
        <translation>Duplikovat</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="159"/>
        <source>Copy the selected item</source>
        <translation>Zkopírovat vybranou položku</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="160"/>
        <source>Remove</source>
        <translation>Odstranit</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="160"/>
        <source>Remove the selected item and everything under it</source>
        <translation>Odstranit vybranou položku i vše pod ní</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="161"/>
        <source>Raise Priority</source>
        <translation>Zvýšit prioritu</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="161"/>
        <source>Move the selected behaviour up: it is tried earlier</source>
        <translation>Posunout vybrané chování výš: zkouší se dříve</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="162"/>
        <source>Lower Priority</source>
        <translation>Snížit prioritu</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="162"/>
        <source>Move the selected behaviour down: it is tried later</source>
        <translation>Posunout vybrané chování níž: zkouší se později</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="163"/>
        <source>Negate</source>
        <translation>Negovat</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="163"/>
        <source>The condition holds when the sensor test fails</source>
        <translation>Podmínka platí, když test senzoru selže</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="164"/>
        <source>Custom</source>
        <translation>Vlastní</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="164"/>
        <source>The behaviour&apos;s action is the registered C++ behaviour of that name</source>
        <translation>Akcí chování je registrované chování v C++ s tímto názvem</translation>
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
        <translation>Přidat podmínku</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="187"/>
        <source>Add a condition on a sensor to the selected behaviour</source>
        <translation>Přidat k vybranému chování podmínku na senzor</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="191"/>
        <source>Add Call</source>
        <translation>Přidat volání</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="192"/>
        <source>Add a call of a behaviour to the selected behaviour</source>
        <translation>Přidat k vybranému chování volání chování</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="248"/>
        <source>a candidate behaviour of this document</source>
        <translation>kandidátní chování tohoto dokumentu</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="248"/>
        <source>a procedure of this document</source>
        <translation>procedura tohoto dokumentu</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="68"/>
        <source>priority</source>
        <translation>priorita</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="69"/>
        <source>blend</source>
        <translation>míchání</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="70"/>
        <source>How the behaviours whose conditions hold are arbitrated: priority (the first one fires) or blend (each adds its weighted move)</source>
        <translation>Jak se rozhoduje mezi chováními, jejichž podmínky platí: priorita (provede se první) nebo míchání (každé přidá svůj vážený pohyb)</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="75"/>
        <source>Arbiter:</source>
        <translation>Rozhodčí:</translation>
    </message>
    <message>
        <location filename="../widgets/behavioureditor.cpp" line="386"/>
        <source>Switch arbiter to %1</source>
        <translation>Přepnout rozhodčího na %1</translation>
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
        <translation>Konstanty</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="122"/>
        <source>Variables</source>
        <translation>Proměnné</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="125"/>
        <source>value %1</source>
        <translation>hodnota %1</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="127"/>
        <source>Behaviours</source>
        <translation>Chování</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="128"/>
        <source>Built-in</source>
        <translation>Vestavěné</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="129"/>
        <source>Custom</source>
        <translation>Vlastní</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="130"/>
        <source>This document</source>
        <translation>Tento dokument</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="143"/>
        <source>a candidate behaviour of this document</source>
        <translation>kandidátní chování tohoto dokumentu</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourpalette.cpp" line="143"/>
        <source>a procedure of this document</source>
        <translation>procedura tohoto dokumentu</translation>
    </message>
</context>
<context>
    <name>bebal::BehaviourTreeModel</name>
    <message>
        <location filename="../widgets/behaviourtreemodel.cpp" line="665"/>
        <source>warning: %1</source>
        <translation>varování: %1</translation>
    </message>
    <message>
        <location filename="../widgets/behaviourtreemodel.cpp" line="724"/>
        <source>Element</source>
        <translation>Prvek</translation>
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
        <translation>Chování se spustí</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="25"/>
        <source>Conditions hold</source>
        <translation>Podmínky platí</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="25"/>
        <source>Expression holds</source>
        <translation>Výraz platí</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="26"/>
        <source>Fires: the behaviour takes control of the robot. Conditions hold: the arbiter finds the behaviour&apos;s conditions true after finding them false. Expression: FITNESS syntax over the trial&apos;s metrics and the variables becomes true. Each stops the trial once, in the first cycle it becomes true.</source>
        <translation>Spustí se: chování převezme řízení robota. Podmínky platí: arbitr zjistí, že podmínky chování platí, poté co neplatily. Výraz: výraz v syntaxi FITNESS nad metrikami pokusu a proměnnými začne platit. Každá zastaví pokus jednou, v prvním cyklu, ve kterém začne platit.</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="30"/>
        <source>The behaviour to watch</source>
        <translation>Sledované chování</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="32"/>
        <source>The robot to watch, or any robot</source>
        <translation>Sledovaný robot nebo kterýkoli robot</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="34"/>
        <source>e.g. NR_OF_BLOCKS_DROPPED &gt;= 3</source>
        <translation>např. NR_OF_BLOCKS_DROPPED &gt;= 3</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="35"/>
        <source>Metrics: MAXIMAL_RUNTIME, ACTUAL_RUNTIME, SIM_TIME, NR_OF_ROBOTS, NR_OF_BLOCKS_DROPPED, BLOCKS_HELD, DISTANCE_TRAVELLED, COLLISIONS, GRIPPER_HOLDING, and the variables</source>
        <translation>Metriky: MAXIMAL_RUNTIME, ACTUAL_RUNTIME, SIM_TIME, NR_OF_ROBOTS, NR_OF_BLOCKS_DROPPED, BLOCKS_HELD, DISTANCE_TRAVELLED, COLLISIONS, GRIPPER_HOLDING a proměnné</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="37"/>
        <source>Add</source>
        <translation>Přidat</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="38"/>
        <source>Add the breakpoint</source>
        <translation>Přidat bod přerušení</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="52"/>
        <source>Untick a breakpoint to keep it without stopping at it</source>
        <translation>Odškrtnutý bod přerušení zůstane v seznamu, ale nezastaví</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="57"/>
        <source>Remove</source>
        <translation>Odstranit</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="58"/>
        <source>Remove the selected breakpoint</source>
        <translation>Odstranit vybraný bod přerušení</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="95"/>
        <location filename="../widgets/breakpointpanel.cpp" line="219"/>
        <source>any robot</source>
        <translation>kterýkoli robot</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="139"/>
        <source>open a project first</source>
        <translation>nejprve otevřete projekt</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="143"/>
        <source>column %1: %2</source>
        <translation>sloupec %1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="173"/>
        <source>write an expression, e.g. COLLISIONS &gt; 0</source>
        <translation>napište výraz, např. COLLISIONS &gt; 0</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="175"/>
        <source>the behaviours have no candidate (a behaviour with conditions) to watch</source>
        <translation>chování nemají kandidáta (chování s podmínkami), kterého by bylo možné sledovat</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="227"/>
        <source>%1 fires (%2)</source>
        <translation>%1 se spustí (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="230"/>
        <source>the conditions of %1 hold (%2)</source>
        <translation>podmínky %1 platí (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="233"/>
        <source>%1 becomes true</source>
        <translation>%1 začne platit</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="240"/>
        <source> — never stops: %1</source>
        <translation> — nikdy nezastaví: %1</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="242"/>
        <source> — never stops: the behaviours have no &apos;%1&apos;</source>
        <translation> — nikdy nezastaví: chování nemají &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="269"/>
        <source>Stopped at %1 s (cycle %2, %3): %4</source>
        <translation>Zastaveno v čase %1 s (cyklus %2, %3): %4</translation>
    </message>
    <message>
        <location filename="../widgets/breakpointpanel.cpp" line="270"/>
        <source>Stopped at %1 s (cycle %2): %3</source>
        <translation>Zastaveno v čase %1 s (cyklus %2): %3</translation>
    </message>
</context>
<context>
    <name>bebal::ChartExport</name>
    <message>
        <location filename="../widgets/chartexport.cpp" line="54"/>
        <source>cannot draw the chart as SVG for &apos;%1&apos;</source>
        <translation>graf nelze vykreslit jako SVG pro &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/chartexport.cpp" line="64"/>
        <source>cannot encode the chart as PNG for &apos;%1&apos;</source>
        <translation>graf nelze zakódovat jako PNG pro &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>bebal::ComparisonChart</name>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="77"/>
        <source>generation</source>
        <translation>generace</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="80"/>
        <source>fitness</source>
        <translation>fitness</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="94"/>
        <source>%1: no such folder (choose run folders, e.g. log/construction-4/run_0001, their LOG_FOLDER, or a sweep folder)</source>
        <translation>%1: taková složka neexistuje (vyberte složky běhů, např. log/construction-4/run_0001, jejich LOG_FOLDER nebo složku příkazu sweep)</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="110"/>
        <source>%1 holds no run (no results.csv in it or in the folders below it): choose a run folder, its LOG_FOLDER or a sweep folder</source>
        <translation>%1 neobsahuje žádný běh (není v ní ani ve složkách pod ní žádný results.csv): vyberte složku běhu, její LOG_FOLDER nebo složku příkazu sweep</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="178"/>
        <source>no runs: add run folders</source>
        <translation>žádné běhy: přidejte složky běhů</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/comparisonchart.cpp" line="179"/>
        <source>%n run(s)</source>
        <translation>
            <numerusform>%n běh</numerusform>
            <numerusform>%n běhy</numerusform>
            <numerusform>%n běhů</numerusform>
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
        <translation>průměr</translation>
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
            <numerusform>%1 fitness podle generací, %n překrytý běh</numerusform>
            <numerusform>%1 fitness podle generací, %n překryté běhy</numerusform>
            <numerusform>%1 fitness podle generací, %n překrytých běhů</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="221"/>
        <source>%1 mean</source>
        <translation>%1, průměr</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="241"/>
        <source>%1 ± sd</source>
        <translation>%1 ± sd</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="253"/>
        <source>linear trend</source>
        <translation>lineární trend</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/comparisonchart.cpp" line="263"/>
        <source>Fitness per generation over %n run(s): mean ± sd</source>
        <translation>
            <numerusform>Fitness podle generací z %n běhu: průměr ± sd</numerusform>
            <numerusform>Fitness podle generací z %n běhů: průměr ± sd</numerusform>
            <numerusform>Fitness podle generací z %n běhů: průměr ± sd</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="273"/>
        <source>Compare runs: add run folders</source>
        <translation>Porovnání běhů: přidejte složky běhů</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="284"/>
        <source>No bands: %1</source>
        <translation>Žádná pásma: %1</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="330"/>
        <source>Fitness of several GA runs compared (Bebal Studio)</source>
        <translation>Porovnání fitness několika běhů GA (Bebal Studio)</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="335"/>
        <source>cannot export the bands: %1</source>
        <translation>pásma nelze exportovat: %1</translation>
    </message>
    <message>
        <location filename="../widgets/comparisonchart.cpp" line="339"/>
        <source>no runs to export: add run folders</source>
        <translation>nejsou žádné běhy k exportu: přidejte složky běhů</translation>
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
        <translation>Porovnat běhy</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="29"/>
        <source>Mean ± sd over the runs</source>
        <translation>Průměr ± sd přes běhy</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="30"/>
        <source>Overlay the runs</source>
        <translation>Překrýt běhy</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="32"/>
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="32"/>
        <source>avg</source>
        <translation>průměr</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="32"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="35"/>
        <source>The line each run shows when overlaid</source>
        <translation>Čára, kterou každý běh zobrazí při překrytí</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="42"/>
        <source>Add Folders…</source>
        <translation>Přidat složky…</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="44"/>
        <source>A run folder (LOG_FOLDER/run_NNNN), a LOG_FOLDER with its runs, or a sweep folder</source>
        <translation>Složka běhu (LOG_FOLDER/run_NNNN), LOG_FOLDER s jeho běhy nebo složka příkazu sweep</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="45"/>
        <source>Remove</source>
        <translation>Odstranit</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="46"/>
        <source>Export…</source>
        <translation>Exportovat…</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="48"/>
        <source>Save the chart as PNG or SVG, or its numbers as CSV</source>
        <translation>Uložit graf jako PNG nebo SVG, nebo jeho čísla jako CSV</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/comparisondialog.cpp" line="106"/>
        <source>%n run(s) added from %1</source>
        <translation>
            <numerusform>%n běh přidán z %1</numerusform>
            <numerusform>%n běhy přidány z %1</numerusform>
            <numerusform>%n běhů přidáno z %1</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="119"/>
        <source>Add Run Folders</source>
        <translation>Přidat složky běhů</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="126"/>
        <source>PNG images (*.png)</source>
        <translation>Obrázky PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="127"/>
        <source>Export Comparison</source>
        <translation>Exportovat porovnání</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="128"/>
        <source>PNG images (*.png);;SVG drawings (*.svg);;CSV tables (*.csv)</source>
        <translation>Obrázky PNG (*.png);;Kresby SVG (*.svg);;Tabulky CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/comparisondialog.cpp" line="137"/>
        <source>exported to %1</source>
        <translation>exportováno do %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/comparisondialog.cpp" line="145"/>
        <source>%1: %n generation(s)</source>
        <translation>
            <numerusform>%1: %n generace</numerusform>
            <numerusform>%1: %n generace</numerusform>
            <numerusform>%1: %n generací</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>bebal::DocumentController</name>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="98"/>
        <source>a new controller for %1</source>
        <translation>nový řídicí systém pro %1</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="100"/>
        <source>behaviours (%1)</source>
        <translation>chování (%1)</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="102"/>
        <source>variables (%1)</source>
        <translation>proměnné (%1)</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="102"/>
        <source>new .var file</source>
        <translation>nový soubor .var</translation>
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
        <translation>%1 (nový řídicí systém)</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="179"/>
        <source>Unsaved changes</source>
        <translation>Neuložené změny</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="179"/>
        <source>Save the changes to this project?</source>
        <translation>Uložit změny v tomto projektu?</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="181"/>
        <source>Not saved yet: %1.</source>
        <translation>Dosud neuloženo: %1.</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/documentcontroller.cpp" line="228"/>
        <source>this folder holds %n experiment(s) (%1): %2 is open; double-click another in the Project dock to switch</source>
        <translation>
            <numerusform>tato složka obsahuje %n experiment (%1): otevřený je %2; pro přepnutí dvakrát klikněte na jiný v panelu Projekt</numerusform>
            <numerusform>tato složka obsahuje %n experimenty (%1): otevřený je %2; pro přepnutí dvakrát klikněte na jiný v panelu Projekt</numerusform>
            <numerusform>tato složka obsahuje %n experimentů (%1): otevřený je %2; pro přepnutí dvakrát klikněte na jiný v panelu Projekt</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="268"/>
        <source>a new controller from the template &apos;%1&apos; for %2: save it to write its .xml, .var and .exp</source>
        <translation>nový řídicí systém ze šablony &apos;%1&apos; pro %2: uložením se zapíší jeho soubory .xml, .var a .exp</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="270"/>
        <source>every robot</source>
        <translation>všechny roboty</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="379"/>
        <location filename="../app/studio/documentcontroller.cpp" line="504"/>
        <source>cannot read &apos;%1&apos;: %2</source>
        <translation>nelze přečíst &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="387"/>
        <location filename="../app/studio/documentcontroller.cpp" line="514"/>
        <source>the poses were not saved: %1</source>
        <translation>polohy nebyly uloženy: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="406"/>
        <source>the new controller has no files yet: use Save As… to choose where they go</source>
        <translation>nový řídicí systém zatím nemá soubory: příkazem Uložit jako… vyberte, kam se uloží</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="526"/>
        <source>cannot copy the world: &apos;%1&apos; would overwrite a file of the saved project</source>
        <translation>svět nelze zkopírovat: &apos;%1&apos; by přepsal soubor ukládaného projektu</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="651"/>
        <location filename="../app/studio/documentcontroller.cpp" line="653"/>
        <source>behaviours</source>
        <translation>chování</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="659"/>
        <location filename="../app/studio/documentcontroller.cpp" line="661"/>
        <source>variables</source>
        <translation>proměnné</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="667"/>
        <location filename="../app/studio/documentcontroller.cpp" line="669"/>
        <source>experiment settings</source>
        <translation>nastavení experimentu</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/documentcontroller.cpp" line="694"/>
        <source>poses of %n body(s)</source>
        <translation>
            <numerusform>polohy %n tělesa</numerusform>
            <numerusform>polohy %n těles</numerusform>
            <numerusform>polohy %n těles</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="646"/>
        <source>the autosaved %1 could not be read, the saved file is used: %2</source>
        <translation>automatické uložení (%1) nelze přečíst, použije se uložený soubor: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="706"/>
        <source>the restored behaviours have errors: the simulation runs the saved ones until they are fixed</source>
        <translation>obnovená chování obsahují chyby: simulace spouští uložená, dokud je neopravíte</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="710"/>
        <source>restored the autosaved %1 of %2 (unsaved: save to keep them)</source>
        <translation>obnoveno automatické uložení (%1) projektu %2 (neuloženo: chcete-li změny zachovat, uložte je)</translation>
    </message>
    <message>
        <location filename="../app/studio/documentcontroller.cpp" line="711"/>
        <source>changes</source>
        <translation>změny</translation>
    </message>
</context>
<context>
    <name>bebal::EvolutionHost</name>
    <message>
        <location filename="../app/studio/evolutionhost.cpp" line="69"/>
        <location filename="../app/studio/evolutionhost.cpp" line="85"/>
        <source>an evolution is already running: stop it first</source>
        <translation>evoluce už běží: nejprve ji zastavte</translation>
    </message>
    <message>
        <location filename="../app/studio/evolutionhost.cpp" line="88"/>
        <source>cannot resume &apos;%1&apos;: %2</source>
        <translation>v &apos;%1&apos; nelze pokračovat: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/evolutionhost.cpp" line="125"/>
        <source>movement logs (LOG_MOVEMENT %1) go to %2</source>
        <translation>záznamy pohybu (LOG_MOVEMENT %1) se ukládají do %2</translation>
    </message>
    <message>
        <location filename="../app/studio/evolutionhost.cpp" line="131"/>
        <source>movement log of generation %1 failed: %2</source>
        <translation>záznam pohybu generace %1 selhal: %2</translation>
    </message>
</context>
<context>
    <name>bebal::ExperimentController</name>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="101"/>
        <source>evolution: %1</source>
        <translation>evoluce: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="143"/>
        <source>open an experiment (.exp) to evolve</source>
        <translation>k evoluci otevřete experiment (.exp)</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="160"/>
        <source>an evolution is already running: stop it first</source>
        <translation>evoluce už běží: nejprve ji zastavte</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="164"/>
        <source>fix the experiment settings first: %1</source>
        <translation>nejprve opravte nastavení experimentu: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="169"/>
        <source>Evolve Unsaved Changes?</source>
        <translation>Vyvíjet s neuloženými změnami?</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="170"/>
        <source>The project has unsaved changes (%1).</source>
        <translation>Projekt má neuložené změny (%1).</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="172"/>
        <source>The run will use the documents as they are in the editors. Its log and checkpoint name the experiment file on disk, so save first to be able to resume the run later.</source>
        <translation>Běh použije dokumenty tak, jak jsou v editorech. Jeho záznam a kontrolní bod odkazují na soubor experimentu na disku, proto jej nejprve uložte, abyste mohli v běhu později pokračovat.</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="174"/>
        <source>Save and Evolve</source>
        <translation>Uložit a vyvíjet</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="175"/>
        <source>Evolve Without Saving</source>
        <translation>Vyvíjet bez uložení</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="200"/>
        <source>cannot evolve:
%1</source>
        <translation>evoluci nelze spustit:
%1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="207"/>
        <source>cannot evolve: %1</source>
        <translation>evoluci nelze spustit: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="210"/>
        <source>evolving into %1</source>
        <translation>evoluce do %1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="220"/>
        <source>cannot resume:
%1</source>
        <translation>v běhu nelze pokračovat:
%1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="228"/>
        <source>resuming %1</source>
        <translation>pokračování běhu %1</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="235"/>
        <source>Evolution paused (running trials finish first)</source>
        <translation>Evoluce pozastavena (běžící pokusy se nejprve dokončí)</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="235"/>
        <source>Evolution continues</source>
        <translation>Evoluce pokračuje</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="241"/>
        <source>Stopping the evolution after the running trials…</source>
        <translation>Evoluce se zastaví po běžících pokusech…</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="248"/>
        <source>nothing to replay: run an evolution first</source>
        <translation>není co přehrát: nejprve spusťte evoluci</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="256"/>
        <source>replaying generation %1, individual %2 (trial seed %3) in the world view</source>
        <translation>přehrává se generace %1, jedinec %2 (semínko pokusu %3) v zobrazení světa</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="270"/>
        <source>best fitness %1 (generation %2, individual %3)</source>
        <translation>nejlepší fitness %1 (generace %2, jedinec %3)</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="276"/>
        <source>the evolution failed: %1; the last checkpoint is intact</source>
        <translation>evoluce selhala: %1; poslední kontrolní bod je neporušený</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/experimentcontroller.cpp" line="280"/>
        <source>finished after %n generation(s): %1</source>
        <translation>
            <numerusform>dokončeno po %n generaci: %1</numerusform>
            <numerusform>dokončeno po %n generacích: %1</numerusform>
            <numerusform>dokončeno po %n generacích: %1</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="283"/>
        <source>target fitness reached in generation %1: %2</source>
        <translation>cílová fitness dosažena v generaci %1: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="286"/>
        <source>stopped before the first generation was completed (no checkpoint yet)</source>
        <translation>zastaveno před dokončením první generace (zatím bez kontrolního bodu)</translation>
    </message>
    <message>
        <location filename="../app/studio/experimentcontroller.cpp" line="287"/>
        <source>stopped; the checkpoint holds generation %1 (Resume… continues it): %2</source>
        <translation>zastaveno; kontrolní bod obsahuje generaci %1 (tlačítko Pokračovat… v ní pokračuje): %2</translation>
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
        <translation>Spustit</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="52"/>
        <location filename="../widgets/experimentpanel.cpp" line="285"/>
        <source>Evolve the experiment&apos;s genes: a new run in LOG_FOLDER/run_NNNN</source>
        <translation>Vyvíjet geny experimentu: nový běh v LOG_FOLDER/run_NNNN</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="53"/>
        <location filename="../widgets/experimentpanel.cpp" line="291"/>
        <source>Pause</source>
        <translation>Pozastavit</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="53"/>
        <source>Pause the evolution after the running trials (again to continue)</source>
        <translation>Pozastavit evoluci po běžících pokusech (opětovným stisknutím pokračovat)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="54"/>
        <source>Stop</source>
        <translation>Zastavit</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="54"/>
        <source>Stop after the running trials; the checkpoint keeps the last completed generation</source>
        <translation>Zastavit po běžících pokusech; kontrolní bod uchová poslední dokončenou generaci</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="55"/>
        <source>Resume…</source>
        <translation>Pokračovat…</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="55"/>
        <source>Continue a stopped or killed run from its folder&apos;s checkpoint</source>
        <translation>Pokračovat v zastaveném nebo přerušeném běhu od kontrolního bodu v jeho složce</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="56"/>
        <source>Export Best .var…</source>
        <translation>Exportovat nejlepší .var…</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="56"/>
        <source>Save the variables with the best individual&apos;s genes</source>
        <translation>Uložit proměnné s geny nejlepšího jedince</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="57"/>
        <source>Open Best Controller</source>
        <translation>Otevřít nejlepší ovladač</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="58"/>
        <source>Load the best individual&apos;s controller (best.xml, with its evolved structure) into the behaviour editor, unsaved</source>
        <translation>Načíst ovladač nejlepšího jedince (best.xml s vyvinutou strukturou) do editoru chování, neuložený</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="59"/>
        <source>Export Results CSV…</source>
        <translation>Exportovat výsledky CSV…</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="59"/>
        <source>Save a copy of the run&apos;s results.csv</source>
        <translation>Uložit kopii souboru results.csv běhu</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="60"/>
        <source>Export Chart…</source>
        <translation>Exportovat graf…</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="60"/>
        <source>Save the fitness chart as a PNG image, an SVG drawing or a CSV table</source>
        <translation>Uložit graf fitness jako obrázek PNG, kresbu SVG nebo tabulku CSV</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="147"/>
        <source>Trends</source>
        <translation>Trendy</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="149"/>
        <source>Linear trend lines (least squares over the generations) on min, avg and max</source>
        <translation>Lineární trendové čáry (metoda nejmenších čtverců přes generace) pro min, průměr a max</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="152"/>
        <source>Compare Runs…</source>
        <translation>Porovnat běhy…</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="153"/>
        <source>Overlay several runs&apos; fitness, or show mean ± sd bands over seeds</source>
        <translation>Překrýt fitness několika běhů nebo zobrazit pásma průměr ± sd přes semínka</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="155"/>
        <source>Heat Map…</source>
        <translation>Tepelná mapa…</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="155"/>
        <source>Where the robots of a run or a generation spent their time</source>
        <translation>Kde roboti běhu nebo generace trávili čas</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="192"/>
        <source>Evolving into %1</source>
        <translation>Evoluce do %1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="193"/>
        <source>Resumed %1 after generation %2</source>
        <translation>Pokračování běhu %1 po generaci %2</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="258"/>
        <source>no run yet</source>
        <translation>zatím žádný běh</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="264"/>
        <source>generation %1/%2 · individual %3/%4</source>
        <translation>generace %1/%2 · jedinec %3/%4</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="271"/>
        <source> · ETA %1</source>
        <translation> · zbývá %1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="273"/>
        <source> · paused</source>
        <translation> · pozastaveno</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="275"/>
        <source> · stopping</source>
        <translation> · zastavuje se</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="286"/>
        <source>Open an experiment (.exp) to evolve</source>
        <translation>K evoluci otevřete experiment (.exp)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="287"/>
        <source>Fix the settings first: %1</source>
        <translation>Nejprve opravte nastavení: %1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="291"/>
        <source>Continue</source>
        <translation>Pokračovat</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="305"/>
        <source>no generation has been evaluated yet: start a run first</source>
        <translation>zatím nebyla vyhodnocena žádná generace: nejprve spusťte běh</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="317"/>
        <source>there is no run yet: start one first</source>
        <translation>zatím neexistuje žádný běh: nejprve nějaký spusťte</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="321"/>
        <source>cannot read &apos;%1&apos;: %2</source>
        <translation>nelze přečíst &apos;%1&apos;: %2</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="346"/>
        <source>Resume Run</source>
        <translation>Pokračovat v běhu</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="354"/>
        <source>Export Best Individual</source>
        <translation>Exportovat nejlepšího jedince</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="354"/>
        <source>Variables (*.var)</source>
        <translation>Proměnné (*.var)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="356"/>
        <source>exported the best individual (fitness %1) to %2</source>
        <translation>nejlepší jedinec (fitness %1) exportován do %2</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="362"/>
        <source>Export Results</source>
        <translation>Exportovat výsledky</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="362"/>
        <source>CSV files (*.csv)</source>
        <translation>Soubory CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="364"/>
        <source>exported the results to %1</source>
        <translation>výsledky exportovány do %1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="369"/>
        <source>PNG images (*.png)</source>
        <translation>Obrázky PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="371"/>
        <source>Export Chart</source>
        <translation>Exportovat graf</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="372"/>
        <source>PNG images (*.png);;SVG drawings (*.svg);;CSV tables (*.csv)</source>
        <translation>Obrázky PNG (*.png);;Kresby SVG (*.svg);;Tabulky CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentpanel.cpp" line="378"/>
        <source>exported the chart to %1</source>
        <translation>graf exportován do %1</translation>
    </message>
</context>
<context>
    <name>bebal::ExperimentSettingsForm</name>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="46"/>
        <source>Probability that two selected parents are crossed over (0–1)</source>
        <translation>Pravděpodobnost křížení dvou vybraných rodičů (0–1)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="47"/>
        <source>Probability that a gene is creep-mutated (0–1, per gene)</source>
        <translation>Pravděpodobnost, že se gen zmutuje posunem (0–1, pro každý gen)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="48"/>
        <source>Individuals per generation</source>
        <translation>Jedinců v generaci</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="49"/>
        <source>The fittest individuals copied unchanged into the next generation (less than the population)</source>
        <translation>Nejlepší jedinci zkopírovaní beze změny do další generace (méně než populace)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="50"/>
        <source>Individuals drawn for each tournament selection (at most the population)</source>
        <translation>Jedinci vybraní do každého turnajového výběru (nejvýše populace)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="51"/>
        <source>Probability that the fitter individual wins a duel of the tournament (0–1)</source>
        <translation>Pravděpodobnost, že zdatnější jedinec vyhraje souboj v turnaji (0–1)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="52"/>
        <source>Creep mutation step as a fraction of the gene&apos;s range (above 0, at most 1)</source>
        <translation>Krok mutace posunem jako podíl rozsahu genu (nad 0, nejvýše 1)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="54"/>
        <source>Generations to evaluate</source>
        <translation>Počet generací k vyhodnocení</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="55"/>
        <source>Trials per individual; the fitness is their average</source>
        <translation>Pokusy na jedince; fitness je jejich průměr</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="56"/>
        <source>Evaluation threads; results are identical for any number</source>
        <translation>Vlákna vyhodnocování; výsledky jsou stejné pro jakýkoli počet</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="57"/>
        <source>all cores</source>
        <translation>všechna jádra</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="62"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="63"/>
        <source>the world&apos;s quit_time</source>
        <translation>quit_time světa</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="64"/>
        <source>MAX_SIM_TIME: simulated seconds per trial</source>
        <translation>MAX_SIM_TIME: simulované sekundy na pokus</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="68"/>
        <source>SEED: seeds the GA and every trial (a whole number)</source>
        <translation>SEED: semínko pro GA a každý pokus (celé číslo)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="71"/>
        <location filename="../widgets/experimentsettingsform.cpp" line="78"/>
        <source>none</source>
        <translation>nenastaveno</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="72"/>
        <source>TARGET_FITNESS: stop as soon as a generation&apos;s best reaches it (empty = run all generations)</source>
        <translation>TARGET_FITNESS: zastavit, jakmile ji dosáhne nejlepší jedinec generace (prázdné = spustit všechny generace)</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="75"/>
        <source>FITNESS: an expression over the trial metrics and the variables, e.g. NR_OF_BLOCKS_DROPPED * 100</source>
        <translation>FITNESS: výraz z metrik pokusu a proměnných, např. NR_OF_BLOCKS_DROPPED * 100</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="79"/>
        <source>ABORT: ends a trial early when it holds, e.g. GRIPPER_HOLDING</source>
        <translation>ABORT: předčasně ukončí pokus, když platí, např. GRIPPER_HOLDING</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="94"/>
        <source>Population</source>
        <translation>Populace</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="95"/>
        <source>Generations</source>
        <translation>Generace</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="96"/>
        <source>Elite</source>
        <translation>Elita</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="97"/>
        <source>Crossover rate</source>
        <translation>Míra křížení</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="98"/>
        <source>Mutation rate</source>
        <translation>Míra mutace</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="99"/>
        <source>Creep</source>
        <translation>Krok mutace</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="100"/>
        <source>Tournament size</source>
        <translation>Velikost turnaje</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="101"/>
        <source>Tournament p</source>
        <translation>p turnaje</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="102"/>
        <source>Trials</source>
        <translation>Pokusy</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="103"/>
        <source>Max sim time</source>
        <translation>Max. čas simulace</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="104"/>
        <source>Seed</source>
        <translation>Semínko</translation>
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
        <translation>Ukončení</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="108"/>
        <source>Target fitness</source>
        <translation>Cílová fitness</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="220"/>
        <source>Open an experiment (.exp) to evolve its genes.</source>
        <translation>Otevřete experiment (.exp), abyste mohli vyvíjet jeho geny.</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="222"/>
        <source>&lt;b&gt;No genes yet&lt;/b&gt;: tick the variables to evolve in the Variables table.</source>
        <translation>&lt;b&gt;Zatím žádné geny&lt;/b&gt;: v tabulce Proměnné zaškrtněte proměnné, které se mají vyvíjet.</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="224"/>
        <source>&lt;b&gt;Genes&lt;/b&gt; (set in the Variables table): %1</source>
        <translation>&lt;b&gt;Geny&lt;/b&gt; (nastavené v tabulce Proměnné): %1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="284"/>
        <source>FITNESS is empty: write the fitness as an expression, e.g. NR_OF_BLOCKS_DROPPED * 100</source>
        <translation>FITNESS je prázdné: zapište fitness jako výraz, např. NR_OF_BLOCKS_DROPPED * 100</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="293"/>
        <source>column %1: %2</source>
        <translation>sloupec %1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="312"/>
        <source>SEED is empty: give a whole number, e.g. 1</source>
        <translation>SEED je prázdné: zadejte celé číslo, např. 1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="313"/>
        <source>SEED must be a whole number from 0 to %1</source>
        <translation>SEED musí být celé číslo od 0 do %1</translation>
    </message>
    <message>
        <location filename="../widgets/experimentsettingsform.cpp" line="330"/>
        <source>TARGET_FITNESS must be a number such as 95.5, or empty for none</source>
        <translation>TARGET_FITNESS musí být číslo, například 95.5, nebo prázdné, pokud nemá být žádné</translation>
    </message>
</context>
<context>
    <name>bebal::FitnessChart</name>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="54"/>
        <source>Fitness per generation</source>
        <translation>Fitness podle generací</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="59"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="60"/>
        <source>avg</source>
        <translation>průměr</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="61"/>
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="63"/>
        <source>generation</source>
        <translation>generace</translation>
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
        <translation>lineární trend</translation>
    </message>
    <message>
        <location filename="../widgets/fitnesschart.cpp" line="225"/>
        <location filename="../widgets/fitnesschart.cpp" line="230"/>
        <source>Minimum, average and maximum fitness per generation (Bebal Studio)</source>
        <translation>Minimální, průměrná a maximální fitness podle generací (Bebal Studio)</translation>
    </message>
</context>
<context>
    <name>bebal::HeatMapDialog</name>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="25"/>
        <source>Trajectory Heat Map</source>
        <translation>Tepelná mapa trajektorií</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="28"/>
        <source>run folder (LOG_FOLDER/run_NNNN)</source>
        <translation>složka běhu (LOG_FOLDER/run_NNNN)</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="31"/>
        <source>all generations</source>
        <translation>všechny generace</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="32"/>
        <source>generation </source>
        <translation>generace </translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="38"/>
        <source> m cells</source>
        <translation> m buňky</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="43"/>
        <source>Browse…</source>
        <translation>Procházet…</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="44"/>
        <source>Show</source>
        <translation>Zobrazit</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="46"/>
        <source>Export PNG…</source>
        <translation>Exportovat PNG…</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="47"/>
        <source>Export CSV…</source>
        <translation>Exportovat CSV…</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="68"/>
        <source>Run Folder</source>
        <translation>Složka běhu</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="87"/>
        <source>open the experiment&apos;s world first: the heat map is drawn over it</source>
        <translation>nejprve otevřete svět experimentu: tepelná mapa se kreslí přes něj</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/heatmapdialog.cpp" line="102"/>
        <source>%n movement log(s), %1 positions (%2 robot-seconds at %3 s per cycle)</source>
        <translation>
            <numerusform>%n záznam pohybu, %1 poloh (%2 robotosekund při %3 s na cyklus)</numerusform>
            <numerusform>%n záznamy pohybu, %1 poloh (%2 robotosekund při %3 s na cyklus)</numerusform>
            <numerusform>%n záznamů pohybu, %1 poloh (%2 robotosekund při %3 s na cyklus)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="107"/>
        <source>; %1 outside the arena, not drawn</source>
        <translation>; %1 mimo arénu, nevykresleno</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="126"/>
        <source>nothing to export: show a run&apos;s heat map first</source>
        <translation>není co exportovat: nejprve zobrazte tepelnou mapu běhu</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="132"/>
        <source>Export Heat Map Grid</source>
        <translation>Exportovat mřížku tepelné mapy</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="132"/>
        <source>Export Heat Map</source>
        <translation>Exportovat tepelnou mapu</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="133"/>
        <source>CSV tables (*.csv)</source>
        <translation>Tabulky CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="133"/>
        <source>PNG images (*.png)</source>
        <translation>Obrázky PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapdialog.cpp" line="142"/>
        <source>exported to %1</source>
        <translation>exportováno do %1</translation>
    </message>
</context>
<context>
    <name>bebal::HeatMapView</name>
    <message>
        <location filename="../widgets/heatmapview.cpp" line="86"/>
        <source>control cycles per %1 m cell (log scale)</source>
        <translation>řídicí cykly na buňku %1 m (logaritmické měřítko)</translation>
    </message>
    <message>
        <location filename="../widgets/heatmapview.cpp" line="134"/>
        <source>cannot encode the heat map as PNG for &apos;%1&apos;</source>
        <translation>tepelnou mapu nelze zakódovat jako PNG pro &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>bebal::LiveProgramUpdater</name>
    <message>
        <location filename="../app/studio/liveprogramupdater.cpp" line="60"/>
        <source>the behaviours have errors: the simulation keeps running the last valid behaviours</source>
        <translation>chování obsahují chyby: simulace dál spouští poslední platná chování</translation>
    </message>
    <message>
        <location filename="../app/studio/liveprogramupdater.cpp" line="61"/>
        <source>the behaviours have errors (%1): the simulation keeps running the last valid behaviours</source>
        <translation>chování obsahují chyby (%1): simulace dál spouští poslední platná chování</translation>
    </message>
    <message>
        <location filename="../app/studio/liveprogramupdater.cpp" line="62"/>
        <source>The behaviours have errors: the simulation keeps running the last valid ones</source>
        <translation>Chování obsahují chyby: simulace dál spouští poslední platná</translation>
    </message>
    <message>
        <location filename="../app/studio/liveprogramupdater.cpp" line="89"/>
        <source>The behaviours are valid again</source>
        <translation>Chování jsou opět platná</translation>
    </message>
    <message>
        <location filename="../app/studio/liveprogramupdater.cpp" line="96"/>
        <source>The behaviours are valid again: the simulation runs them</source>
        <translation>Chování jsou opět platná: simulace je spouští</translation>
    </message>
    <message>
        <location filename="../app/studio/liveprogramupdater.cpp" line="97"/>
        <source>The simulation runs the edited behaviours</source>
        <translation>Simulace spouští upravená chování</translation>
    </message>
</context>
<context>
    <name>bebal::LiveSession</name>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="270"/>
        <location filename="../core/experiment/livesession.cpp" line="536"/>
        <source>the simulation stopped at %1 s: %2</source>
        <translation>simulace se zastavila v čase %1 s: %2</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="272"/>
        <location filename="../core/experiment/livesession.cpp" line="540"/>
        <source>the simulation stopped at %1 s: unknown error in a behaviour</source>
        <translation>simulace se zastavila v čase %1 s: neznámá chyba v chování</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="324"/>
        <source>the trial was over: started again from the beginning</source>
        <translation>pokus skončil: spuštěn znovu od začátku</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="368"/>
        <source>the trial is over at %1 s: reset to run it again</source>
        <translation>pokus skončil v čase %1 s: chcete-li ho spustit znovu, resetujte ho</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="402"/>
        <source>variable &apos;%1&apos; is not used by the behaviours: the running simulation is unchanged</source>
        <translation>proměnnou &apos;%1&apos; chování nepoužívají: běžící simulace se nemění</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="406"/>
        <source>variable &apos;%1&apos; must be a finite number</source>
        <translation>proměnná &apos;%1&apos; musí být konečné číslo</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="421"/>
        <source>pause the simulation to move robots and blocks</source>
        <translation>chcete-li přesouvat roboty a kostky, pozastavte simulaci</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="447"/>
        <source>block &apos;%1&apos; is held by a robot: open its gripper first</source>
        <translation>kostku &apos;%1&apos; drží robot: nejprve otevřete jeho chapadlo</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="482"/>
        <source>the edited behaviours control a robot this world does not have: the simulation keeps its program</source>
        <translation>upravená chování ovládají robota, kterého tento svět nemá: simulace si ponechá svůj program</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="494"/>
        <source>the edited behaviours could not start: %1</source>
        <translation>upravená chování se nepodařilo spustit: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="497"/>
        <source>the edited behaviours could not start: unknown error in a behaviour</source>
        <translation>upravená chování se nepodařilo spustit: neznámá chyba v chování</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="522"/>
        <source>the robots run the edited behaviours from %1 s</source>
        <translation>roboty vykonávají upravená chování od času %1 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="554"/>
        <source>the trial is over at %1 s</source>
        <translation>pokus skončil v čase %1 s</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="576"/>
        <source>the movement log could not be written: %1</source>
        <translation>záznam pohybu se nepodařilo zapsat: %1</translation>
    </message>
    <message>
        <location filename="../core/experiment/livesession.cpp" line="578"/>
        <source>movement log of the trial up to %1 s written to %2</source>
        <translation>záznam pohybu pokusu do času %1 s byl zapsán do %2</translation>
    </message>
</context>
<context>
    <name>bebal::LogConsole</name>
    <message>
        <location filename="../widgets/logconsole.cpp" line="27"/>
        <source>debug</source>
        <translation>ladění</translation>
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
        <translation>varování</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="34"/>
        <source>error</source>
        <translation>chyba</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="49"/>
        <source>Everything</source>
        <translation>Vše</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="50"/>
        <source>Info and above</source>
        <translation>Informace a vyšší</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="51"/>
        <source>Warnings and errors</source>
        <translation>Varování a chyby</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="52"/>
        <source>Errors only</source>
        <translation>Pouze chyby</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="54"/>
        <source>Lowest level shown</source>
        <translation>Nejnižší zobrazená úroveň</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="56"/>
        <source>Clear</source>
        <translation>Vymazat</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="57"/>
        <source>Forget every entry</source>
        <translation>Zapomenout všechny záznamy</translation>
    </message>
    <message>
        <location filename="../widgets/logconsole.cpp" line="58"/>
        <source>Show:</source>
        <translation>Zobrazit:</translation>
    </message>
</context>
<context>
    <name>bebal::MainWindow</name>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="115"/>
        <source>New &amp;Controller…</source>
        <translation>Nový &amp;řídicí systém…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="116"/>
        <source>Start a new controller from a template for the open world (or for a world you choose)</source>
        <translation>Začít nový řídicí systém ze šablony pro otevřený svět (nebo pro svět, který vyberete)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="117"/>
        <source>New &amp;Experiment…</source>
        <translation>Nový &amp;experiment…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="118"/>
        <source>Write a new experiment folder for a world: robots, starter controller and GA settings</source>
        <translation>Vytvořit novou složku experimentu pro svět: roboty, počáteční řídicí systém a nastavení GA</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="119"/>
        <source>&amp;Open…</source>
        <translation>&amp;Otevřít…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="120"/>
        <source>Open an experiment (.exp) or any of its files (.xml, .var, .world, .cfg)</source>
        <translation>Otevřít experiment (.exp) nebo kterýkoli z jeho souborů (.xml, .var, .world, .cfg)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="121"/>
        <source>Open &amp;Folder…</source>
        <translation>Otevřít &amp;složku…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="122"/>
        <source>Open an experiment folder</source>
        <translation>Otevřít složku experimentu</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="123"/>
        <source>&amp;Reload from Disk</source>
        <translation>Znovu načíst z &amp;disku</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="124"/>
        <source>Open the project&apos;s files again</source>
        <translation>Znovu otevřít soubory projektu</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="125"/>
        <source>&amp;Save</source>
        <translation>&amp;Uložit</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="126"/>
        <source>Save the changed behaviours, variables, experiment and world poses</source>
        <translation>Uložit změněná chování, proměnné, experiment a polohy ve světě</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="127"/>
        <source>Save &amp;As…</source>
        <translation>Uložit j&amp;ako…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="128"/>
        <source>Save the behaviours, variables and experiment under a new name</source>
        <translation>Uložit chování, proměnné a experiment pod novým názvem</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="129"/>
        <source>&amp;Close Project</source>
        <translation>&amp;Zavřít projekt</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="129"/>
        <source>Close the project</source>
        <translation>Zavřít projekt</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="130"/>
        <source>&amp;Quit</source>
        <translation>U&amp;končit</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="130"/>
        <source>Quit Bebal Studio</source>
        <translation>Ukončit Bebal Studio</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="131"/>
        <source>&amp;Undo</source>
        <translation>&amp;Zpět</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="134"/>
        <source>&amp;Redo</source>
        <translation>Z&amp;novu</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="137"/>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Klávesové zkratky</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="137"/>
        <source>List the keyboard shortcuts</source>
        <translation>Zobrazit seznam klávesových zkratek</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="138"/>
        <source>&amp;About Bebal Studio</source>
        <translation>&amp;O aplikaci Bebal Studio</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="138"/>
        <source>Version and licence</source>
        <translation>Verze a licence</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="139"/>
        <source>&amp;Plugins…</source>
        <translation>&amp;Zásuvné moduly…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="139"/>
        <source>The plugins the studio loads at start-up</source>
        <translation>Zásuvné moduly, které studio načte při spuštění</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="140"/>
        <source>About &amp;Qt</source>
        <translation>O &amp;Qt</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="140"/>
        <source>The Qt version in use</source>
        <translation>Používaná verze Qt</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="145"/>
        <source>Play/Pause</source>
        <translation>Spustit/Pozastavit</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="163"/>
        <source>Behaviours</source>
        <translation>Chování</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="164"/>
        <source>Variables</source>
        <translation>Proměnné</translation>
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
        <translation>Časová osa</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="188"/>
        <source>Breakpoints</source>
        <translation>Body přerušení</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="191"/>
        <source>Watches</source>
        <translation>Sledování</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="199"/>
        <source>File</source>
        <translation>Soubor</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="205"/>
        <source>View</source>
        <translation>Zobrazení</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="222"/>
        <source>&amp;File</source>
        <translation>&amp;Soubor</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="226"/>
        <source>Open &amp;Recent</source>
        <translation>Otevřít &amp;nedávné</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="235"/>
        <source>&amp;Edit</source>
        <translation>Úp&amp;ravy</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="240"/>
        <source>P&amp;references</source>
        <translation>&amp;Předvolby</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="242"/>
        <source>&amp;View</source>
        <translation>&amp;Zobrazit</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="250"/>
        <source>&amp;Simulation</source>
        <translation>Si&amp;mulace</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="257"/>
        <source>&amp;Help</source>
        <translation>&amp;Nápověda</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="297"/>
        <source>The trial is over at %1 s (reset to run it again)</source>
        <translation>Pokus skončil v čase %1 s (resetem jej spustíte znovu)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="318"/>
        <source>x %1 m  y %2 m</source>
        <translation>x %1 m  y %2 m</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="347"/>
        <source>Could not save</source>
        <translation>Nepodařilo se uložit</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="351"/>
        <source>saved %1</source>
        <translation>uloženo: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="352"/>
        <source>Nothing to save</source>
        <translation>Není co uložit</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/studio/mainwindow.cpp" line="352"/>
        <source>Saved %n file(s)</source>
        <translation>
            <numerusform>Uložen %n soubor</numerusform>
            <numerusform>Uloženy %n soubory</numerusform>
            <numerusform>Uloženo %n souborů</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="384"/>
        <source>opened %1</source>
        <translation>otevřeno: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="409"/>
        <source>Opened %1</source>
        <translation>Otevřeno: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="414"/>
        <source>could not open %1:</source>
        <translation>nepodařilo se otevřít %1:</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="421"/>
        <source>Could not open</source>
        <translation>Nepodařilo se otevřít</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="421"/>
        <source>%1 could not be opened; nothing was changed.</source>
        <translation>%1 se nepodařilo otevřít; nic se nezměnilo.</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="424"/>
        <source>
… and %1 more</source>
        <translation>
… a dalších %1</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="437"/>
        <source>%1 needs plugins the studio has not loaded: %2</source>
        <translation>%1 potřebuje zásuvné moduly, které studio nenačetlo: %2</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="439"/>
        <source>Plugins missing</source>
        <translation>Chybějící zásuvné moduly</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="440"/>
        <source>%1 names plugins in its PLUGINS line that do not exist:
%2

Build them first (docs/extending.md); nothing was opened.</source>
        <translation>%1 uvádí v řádku PLUGINS zásuvné moduly, které neexistují:
%2

Nejprve je sestavte (docs/extending.md); nic nebylo otevřeno.</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="445"/>
        <source>Load plugins</source>
        <translation>Načíst zásuvné moduly</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="446"/>
        <source>%1 needs plugins the studio has not loaded:
%2</source>
        <translation>%1 potřebuje zásuvné moduly, které studio nenačetlo:
%2</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="447"/>
        <source>Plugins are loaded when the studio starts. Restart the studio with them and open %1?</source>
        <translation>Zásuvné moduly se načítají při spuštění studia. Restartovat studio s nimi a otevřít %1?</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="448"/>
        <source>Restart with Plugins</source>
        <translation>Restartovat se zásuvnými moduly</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="465"/>
        <source>Open</source>
        <translation>Otevřít</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="472"/>
        <source>Open Experiment Folder</source>
        <translation>Otevřít složku experimentu</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="483"/>
        <source>Save Project As</source>
        <translation>Uložit projekt jako</translation>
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
        <translation>Uložit nový řídicí systém jako</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="519"/>
        <source>New Controller for a World</source>
        <translation>Nový řídicí systém pro svět</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="520"/>
        <source>Stage worlds and Player configs (*.world *.cfg);;All files (*)</source>
        <translation>Světy Stage a konfigurace Player (*.world *.cfg);;Všechny soubory (*)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="551"/>
        <source>Clear List</source>
        <translation>Vymazat seznam</translation>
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
        <translation>Klávesové zkratky</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="684"/>
        <source>&lt;table&gt;%1&lt;/table&gt;&lt;p&gt;In the world view: wheel zooms around the cursor, dragging empty space pans, clicking a robot inspects it, dragging a robot or block moves it while paused (Shift+drag turns it).&lt;/p&gt;</source>
        <translation>&lt;table&gt;%1&lt;/table&gt;&lt;p&gt;V zobrazení světa: kolečkem myši přibližujete kolem kurzoru, tažením prázdného místa posouváte pohled, kliknutím na robota zobrazíte jeho senzory, tažením robota nebo bloku jej při pozastavení přesunete (Shift+tažení jej otáčí).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="702"/>
        <source>plugin list saved: it takes effect when the studio starts again</source>
        <translation>seznam zásuvných modulů uložen: projeví se při příštím spuštění studia</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="711"/>
        <source>About Bebal Studio</source>
        <translation>O aplikaci Bebal Studio</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="712"/>
        <source>&lt;h3&gt;Bebal Studio %1&lt;/h3&gt;&lt;p&gt;Design behaviour-based robot controllers, watch them in an embedded 2D simulator and evolve their parameters with a genetic algorithm.&lt;/p&gt;&lt;p&gt;A re-creation of the 2009 Bebal library.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Bebal Studio %1&lt;/h3&gt;&lt;p&gt;Navrhujte řídicí systémy robotů založené na chování, sledujte je ve vestavěném 2D simulátoru a vyvíjejte jejich parametry genetickým algoritmem.&lt;/p&gt;&lt;p&gt;Nové zpracování knihovny Bebal z roku 2009.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="743"/>
        <source>Evolution Running</source>
        <translation>Evoluce běží</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="744"/>
        <source>An evolution is running. Quit anyway? It stops after the running trials; Resume… continues it from its last completed generation.</source>
        <translation>Běží evoluce. Přesto ukončit? Zastaví se po běžících pokusech; Pokračovat… v ní pokračuje od poslední dokončené generace.</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="761"/>
        <source>Export &amp;Video…</source>
        <translation>Exportovat &amp;video…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="763"/>
        <source>Film the trial as the world view shows it (.mp4 or .avi)</source>
        <translation>Natočit pokus tak, jak ho ukazuje zobrazení světa (.mp4 nebo .avi)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="768"/>
        <source>&amp;Analysis</source>
        <translation>&amp;Analýza</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="769"/>
        <source>&amp;Compare Runs…</source>
        <translation>&amp;Porovnat běhy…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="775"/>
        <source>Trajectory &amp;Heat Map…</source>
        <translation>&amp;Tepelná mapa trajektorií…</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="795"/>
        <source>could not load %1 into the editor:</source>
        <translation>%1 se nepodařilo načíst do editoru:</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="800"/>
        <source>loaded the best controller %1 into the editor (unsaved: Save writes it as the project&apos;s behaviours; Undo takes it back)</source>
        <translation>nejlepší ovladač %1 načten do editoru (neuložený: Uložit jej zapíše jako chování projektu; Zpět jej vrátí)</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="811"/>
        <source>compare runs: %1</source>
        <translation>porovnání běhů: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="827"/>
        <source>heat map: %1</source>
        <translation>tepelná mapa: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="838"/>
        <source>export video: open a world or an experiment first</source>
        <translation>export videa: nejprve otevřete svět nebo experiment</translation>
    </message>
    <message>
        <location filename="../app/studio/mainwindow.cpp" line="863"/>
        <source>export video: %1 frames, codec %2</source>
        <translation>export videa: %1 snímků, kodek %2</translation>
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
        <translation>Nový řídicí systém</translation>
    </message>
    <message>
        <location filename="../widgets/newcontrollerdialog.cpp" line="19"/>
        <source>A new, unsaved controller for the robots of &lt;b&gt;%1&lt;/b&gt;. Pick a starter template; it runs at once, and Save asks where to write its files.</source>
        <translation>Nový, neuložený řídicí systém pro roboty světa &lt;b&gt;%1&lt;/b&gt;. Vyberte počáteční šablonu; hned se spustí a při uložení se zeptá, kam zapsat jeho soubory.</translation>
    </message>
    <message>
        <location filename="../widgets/newcontrollerdialog.cpp" line="27"/>
        <source>&amp;Template:</source>
        <translation>Ša&amp;blona:</translation>
    </message>
    <message>
        <location filename="../widgets/newcontrollerdialog.cpp" line="29"/>
        <source>&amp;Robots to control:</source>
        <translation>&amp;Řízení roboti:</translation>
    </message>
    <message>
        <location filename="../widgets/newcontrollerdialog.cpp" line="35"/>
        <source>&amp;Create</source>
        <translation>&amp;Vytvořit</translation>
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
        <translation>Svět</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="79"/>
        <source>The Stage world (.world) or Player configuration (.cfg) to experiment in, and where the experiment goes.</source>
        <translation>Svět Stage (.world) nebo konfigurace Player (.cfg), ve které se experimentuje, a kam se experiment uloží.</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="88"/>
        <source>&amp;Browse…</source>
        <translation>&amp;Procházet…</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="89"/>
        <source>Br&amp;owse…</source>
        <translation>Pro&amp;cházet…</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="91"/>
        <source>&amp;World file:</source>
        <translation>Soubor &amp;světa:</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="93"/>
        <source>&amp;Name:</source>
        <translation>&amp;Název:</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="94"/>
        <source>&amp;Folder:</source>
        <translation>S&amp;ložka:</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="95"/>
        <source>The folder gets NAME.exp, NAME.xml and NAME.var; the experiment names the world where it is (its includes and bitmaps stay beside it).</source>
        <translation>Do složky se zapíší NAME.exp, NAME.xml a NAME.var; experiment odkazuje na svět tam, kde je (jeho vkládané soubory a bitmapy zůstávají u něj).</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="102"/>
        <source>World for the Experiment</source>
        <translation>Svět pro experiment</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="103"/>
        <source>Stage worlds and Player configs (*.world *.cfg);;All files (*)</source>
        <translation>Světy Stage a konfigurace Player (*.world *.cfg);;Všechny soubory (*)</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="108"/>
        <source>Folder for the Experiment</source>
        <translation>Složka pro experiment</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="135"/>
        <source>Robots</source>
        <translation>Roboti</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="136"/>
        <source>The robots the new controller drives; the others stay where they are.</source>
        <translation>Roboti, které nový řídicí systém řídí; ostatní zůstanou, kde jsou.</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="150"/>
        <source>Controller</source>
        <translation>Řídicí systém</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="151"/>
        <source>The starter controller: it validates and runs at once, and its variables are the genes to evolve.</source>
        <translation>Počáteční řídicí systém: hned projde kontrolou a běží a jeho proměnné jsou geny k evoluci.</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="162"/>
        <source>Evolution</source>
        <translation>Evoluce</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="163"/>
        <source>The genetic algorithm&apos;s main settings, and how long each trial runs.</source>
        <translation>Hlavní nastavení genetického algoritmu a délka každého pokusu.</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="181"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="185"/>
        <source>The rest are the thesis&apos;s: crossover 0.8, mutation 0.5, 2 elites, tournaments of 2. The Experiment dock changes any of them later.</source>
        <translation>Ostatní jsou podle diplomové práce: křížení 0.8, mutace 0.5, 2 elitní jedinci, turnaje po 2. Kterékoli z nich později změníte v panelu Experiment.</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="189"/>
        <source>&amp;Population:</source>
        <translation>&amp;Populace:</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="190"/>
        <source>&amp;Generations:</source>
        <translation>&amp;Generace:</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="191"/>
        <source>&amp;Seed:</source>
        <translation>&amp;Semínko:</translation>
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
            <numerusform>%n robot ve světě %1 × %2 m.</numerusform>
            <numerusform>%n roboti ve světě %1 × %2 m.</numerusform>
            <numerusform>%n robotů ve světě %1 × %2 m.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="259"/>
        <location filename="../widgets/newexperimentwizard.cpp" line="265"/>
        <source>choose a world file</source>
        <translation>vyberte soubor světa</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="261"/>
        <source>loading the world…</source>
        <translation>načítá se svět…</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="267"/>
        <source>this world has no robots (position models) to control</source>
        <translation>tento svět nemá roboty (modely position), které by šlo řídit</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="271"/>
        <source>give the experiment a name that can be a file name</source>
        <translation>dejte experimentu název, který může být názvem souboru</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="273"/>
        <source>choose a folder</source>
        <translation>vyberte složku</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="277"/>
        <source>%1 exists already: choose another name or folder</source>
        <translation>%1 už existuje: vyberte jiný název nebo složku</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="293"/>
        <source>Finish writes %1.exp, .xml and .var into %2 and opens the experiment.</source>
        <translation>Dokončení zapíše %1.exp, .xml a .var do %2 a otevře experiment.</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="335"/>
        <source>Nothing was written: %1</source>
        <translation>Nic se nezapsalo: %1</translation>
    </message>
    <message>
        <location filename="../widgets/newexperimentwizard.cpp" line="337"/>
        <source>The experiment could not be written.

%1</source>
        <translation>Experiment se nepodařilo zapsat.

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
        <translation>Zásuvné moduly přidávají senzory, chování, fitness funkce a podmínky přerušení. Změny se projeví při příštím spuštění studia.</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="28"/>
        <source>&amp;Add…</source>
        <translation>Při&amp;dat…</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="29"/>
        <source>&amp;Remove</source>
        <translation>&amp;Odebrat</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="39"/>
        <source>Add Plugin</source>
        <translation>Přidat zásuvný modul</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="39"/>
        <source>Plugins (*.so)</source>
        <translation>Zásuvné moduly (*.so)</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="52"/>
        <source>loaded</source>
        <translation>načten</translation>
    </message>
    <message>
        <location filename="../widgets/pluginsdialog.cpp" line="56"/>
        <source>not loaded yet</source>
        <translation>zatím nenačten</translation>
    </message>
</context>
<context>
    <name>bebal::PopulationModel</name>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="42"/>
        <location filename="../widgets/populationmodel.cpp" line="158"/>
        <source>failed</source>
        <translation>selhal</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="42"/>
        <source>FITNESS %1 = %2</source>
        <translation>FITNESS %1 = %2</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="44"/>
        <source>terms (they add up to the fitness):</source>
        <translation>členy (jejich součet je fitness):</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="44"/>
        <source>linearised contribution of each metric (m · ∂f/∂m):</source>
        <translation>linearizovaný příspěvek každé metriky (m · ∂f/∂m):</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="50"/>
        <source>metrics (mean over the trials):</source>
        <translation>metriky (průměr přes pokusy):</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="175"/>
        <source>failed: %1 (fitness 0)</source>
        <translation>selhal: %1 (fitness 0)</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="183"/>
        <source>double-click to replay individual %1 of generation %2 in the world view</source>
        <translation>dvojitým kliknutím přehrajete jedince %1 z generace %2 v zobrazení světa</translation>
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
        <translation>Pořadí jedince v jeho generaci</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="217"/>
        <source>Fitness, averaged over the trials (0 if a trial failed)</source>
        <translation>Fitness, průměr přes pokusy (0, pokud některý pokus selhal)</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="219"/>
        <source>Wall time of the individual&apos;s trials, milliseconds</source>
        <translation>Reálný čas pokusů jedince v milisekundách</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="221"/>
        <source>Simulated time of the individual&apos;s trials, seconds</source>
        <translation>Simulovaný čas pokusů jedince v sekundách</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="224"/>
        <source>The term &apos;%1&apos; of FITNESS for this individual (the terms add up to its fitness)</source>
        <translation>Člen &apos;%1&apos; výrazu FITNESS pro tohoto jedince (součet členů je jeho fitness)</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="226"/>
        <source>The linearised contribution of %1 to this individual&apos;s fitness, m · ∂f/∂m (what 1 % more of it would add, × 100)</source>
        <translation>Linearizovaný příspěvek %1 k fitness tohoto jedince, m · ∂f/∂m (kolik by přidalo její zvýšení o 1 %, × 100)</translation>
    </message>
    <message>
        <location filename="../widgets/populationmodel.cpp" line="229"/>
        <source>Gene %1</source>
        <translation>Gen %1</translation>
    </message>
</context>
<context>
    <name>bebal::PopulationTable</name>
    <message>
        <location filename="../widgets/populationtable.cpp" line="36"/>
        <source>Double-click an individual to replay its trial in the world view</source>
        <translation>Dvojitým kliknutím na jedince přehrajete jeho pokus v zobrazení světa</translation>
    </message>
    <message>
        <location filename="../widgets/populationtable.cpp" line="46"/>
        <source>Replay</source>
        <translation>Přehrát</translation>
    </message>
    <message>
        <location filename="../widgets/populationtable.cpp" line="81"/>
        <source>Population: no generation evaluated yet</source>
        <translation>Populace: zatím nebyla vyhodnocena žádná generace</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/populationtable.cpp" line="83"/>
        <source>Population of generation %1: %n individual(s) evaluated</source>
        <translation>
            <numerusform>Populace generace %1: vyhodnocen %n jedinec</numerusform>
            <numerusform>Populace generace %1: vyhodnoceni %n jedinci</numerusform>
            <numerusform>Populace generace %1: vyhodnoceno %n jedinců</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>bebal::ProjectDock</name>
    <message>
        <location filename="../widgets/projectdock.cpp" line="52"/>
        <source>No project is open.</source>
        <translation>Není otevřen žádný projekt.</translation>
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
        <translation>Chování (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/projectfilesmodel.cpp" line="141"/>
        <source>Variables (%1)</source>
        <translation>Proměnné (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/projectfilesmodel.cpp" line="143"/>
        <source>Worlds (%1)</source>
        <translation>Světy (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/projectfilesmodel.cpp" line="144"/>
        <source>Player configs (%1)</source>
        <translation>Konfigurace Player (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/projectfilesmodel.cpp" line="177"/>
        <source>%1 (open)</source>
        <translation>%1 (otevřený)</translation>
    </message>
    <message>
        <location filename="../widgets/projectfilesmodel.cpp" line="206"/>
        <source>File</source>
        <translation>Soubor</translation>
    </message>
</context>
<context>
    <name>bebal::RecoveryStore</name>
    <message>
        <location filename="../app/studio/recoverystore.cpp" line="57"/>
        <source>cannot create the recovery folder &apos;%1&apos;</source>
        <translation>nelze vytvořit složku pro obnovení &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>bebal::RegistryTexts</name>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="5"/>
        <source>ring of 16 sonars at the Pioneer 2DX poses, 0–5 m</source>
        <translation>prstenec 16 sonarů v polohách robota Pioneer 2DX, 0–5 m</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="6"/>
        <source>minimum range of a transducer group compared with a threshold</source>
        <translation>nejmenší vzdálenost skupiny měničů porovnaná s prahem</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="7"/>
        <source>direction</source>
        <translation>směr</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="8"/>
        <source>transducer group</source>
        <translation>skupina měničů</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="9"/>
        <source>comparison</source>
        <translation>porovnání</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="10"/>
        <source>smaller or greater</source>
        <translation>menší nebo větší</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="11"/>
        <source>range</source>
        <translation>vzdálenost</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="12"/>
        <source>threshold</source>
        <translation>práh</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="13"/>
        <source>SICK-like laser scanner, 180°, 181 samples, 0–8 m; robots are bright returns</source>
        <translation>laserový skener podobný SICK, 180°, 181 vzorků, 0–8 m; roboty dávají jasný odraz</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="14"/>
        <source>minimum range of a scan sector compared with a threshold</source>
        <translation>nejmenší vzdálenost v sektoru skenu porovnaná s prahem</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="15"/>
        <source>scan sector</source>
        <translation>sektor skenu</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="16"/>
        <source>smaller or greater, all or robots only</source>
        <translation>menší nebo větší, vše nebo jen roboty</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="17"/>
        <source>colour camera (Stage blobfinder), 60° field of view, 80×60 px, sees 0–8 m, occluded by walls and objects; blob ranges are metres from the camera to the blob&apos;s nearest visible point</source>
        <translation>barevná kamera (blobfinder ze Stage), zorné pole 60°, 80×60 px, vidí 0–8 m, zakrývají ji stěny a předměty; vzdálenosti skvrn jsou metry od kamery k nejbližšímu viditelnému bodu skvrny</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="18"/>
        <source>sees a blob of any colour (thesis BlobSensor::eval with 0 arguments)</source>
        <translation>vidí skvrnu libovolné barvy (BlobSensor::eval z práce s 0 argumenty)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="19"/>
        <source>sees a blob of the colour</source>
        <translation>vidí skvrnu dané barvy</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="20"/>
        <source>colour</source>
        <translation>barva</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="21"/>
        <source>0xRRGGBB or COLOR_*</source>
        <translation>0xRRGGBB nebo COLOR_*</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="22"/>
        <source>the nearest blob of the colour compared with a threshold</source>
        <translation>nejbližší skvrna dané barvy porovnaná s prahem</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="23"/>
        <source>sees a blob of the colour that is not next to a blob of the other colour (e.g. a block not held by a robot)</source>
        <translation>vidí skvrnu dané barvy, která není vedle skvrny druhé barvy (např. kostku, kterou nedrží robot)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="24"/>
        <source>relation</source>
        <translation>vztah</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="25"/>
        <source>BLOB_NOT_NEAR_COLOR</source>
        <translation>BLOB_NOT_NEAR_COLOR</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="26"/>
        <source>other colour</source>
        <translation>druhá barva</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="27"/>
        <source>two-paddle gripper at the front, with a break-beam</source>
        <translation>dvoučelisťové chapadlo vpředu se světelnou závorou</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="28"/>
        <source>tests the gripper&apos;s state</source>
        <translation>testuje stav chapadla</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="29"/>
        <source>state</source>
        <translation>stav</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="30"/>
        <source>what to test</source>
        <translation>co testovat</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="31"/>
        <source>the differential drive</source>
        <translation>diferenciální pohon</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="32"/>
        <source>tests the drive</source>
        <translation>testuje pohon</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="33"/>
        <source>the simulated world itself</source>
        <translation>samotný simulovaný svět</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="34"/>
        <source>simulated time compared with a threshold</source>
        <translation>simulovaný čas porovnaný s prahem</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="35"/>
        <source>query</source>
        <translation>dotaz</translation>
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
        <translation>robot je uvnitř zóny</translation>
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
        <translation>zóna světa</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="43"/>
        <source>minimum over the two front transducers (±10°)</source>
        <translation>minimum ze dvou předních měničů (±10°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="44"/>
        <source>minimum over front-right (−30°, −50°)</source>
        <translation>minimum vpředu vpravo (−30°, −50°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="45"/>
        <source>minimum over right side (−90°)</source>
        <translation>minimum na pravé straně (−90°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="46"/>
        <source>minimum over rear-right (−130°, −150°)</source>
        <translation>minimum vzadu vpravo (−130°, −150°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="47"/>
        <source>minimum over the two rear transducers (±170°)</source>
        <translation>minimum ze dvou zadních měničů (±170°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="48"/>
        <source>minimum over rear-left (130°, 150°)</source>
        <translation>minimum vzadu vlevo (130°, 150°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="49"/>
        <source>minimum over left side (90°)</source>
        <translation>minimum na levé straně (90°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="50"/>
        <source>minimum over front-left (30°, 50°)</source>
        <translation>minimum vpředu vlevo (30°, 50°)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="51"/>
        <source>minimum over all 16 transducers</source>
        <translation>minimum ze všech 16 měničů</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="52"/>
        <source>holds if the group&apos;s minimum range is below the threshold</source>
        <translation>platí, je-li nejmenší vzdálenost skupiny pod prahem</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="53"/>
        <source>holds if the group&apos;s minimum range is above the threshold</source>
        <translation>platí, je-li nejmenší vzdálenost skupiny nad prahem</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="54"/>
        <source>minimum over the middle 60° of the scan</source>
        <translation>minimum z prostředních 60° skenu</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="55"/>
        <source>minimum over the left 60°</source>
        <translation>minimum z levých 60°</translation>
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
        <translation>platí, je-li nejmenší vzdálenost v sektoru pod prahem</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="59"/>
        <source>holds if the sector&apos;s minimum range is above the threshold</source>
        <translation>platí, je-li nejmenší vzdálenost v sektoru nad prahem</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="60"/>
        <source>holds if another robot (a bright return) is closer than the threshold</source>
        <translation>platí, je-li jiný robot (jasný odraz) blíže než práh</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="61"/>
        <source>holds if no other robot is within the threshold</source>
        <translation>platí, není-li v rámci prahu žádný jiný robot</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="62"/>
        <source>holds if the nearest blob of the colour is closer than the threshold</source>
        <translation>platí, je-li nejbližší skvrna dané barvy blíže než práh</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="63"/>
        <source>holds if a blob of the colour is seen and the nearest is farther than the threshold</source>
        <translation>platí, je-li vidět skvrnu dané barvy a nejbližší je dál než práh</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="64"/>
        <source>holds if a blob of the first colour is seen with no blob of the second colour within 1 m of it</source>
        <translation>platí, je-li vidět skvrnu první barvy a do 1 m od ní není žádná skvrna druhé barvy</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="65"/>
        <source>holds if an object is grasped</source>
        <translation>platí, je-li uchopen předmět</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="66"/>
        <source>holds if no object is grasped</source>
        <translation>platí, není-li uchopen žádný předmět</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="67"/>
        <source>holds if the paddles are open</source>
        <translation>platí, jsou-li čelisti otevřené</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="68"/>
        <source>holds if the paddles are closed</source>
        <translation>platí, jsou-li čelisti zavřené</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="69"/>
        <source>holds if something is between the paddles</source>
        <translation>platí, je-li mezi čelistmi něco</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="70"/>
        <source>open the paddles (releases a held object in front)</source>
        <translation>otevřít čelisti (pustí držený předmět před robotem)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="71"/>
        <source>close the paddles (grasps an object between them)</source>
        <translation>zavřít čelisti (uchopí předmět mezi nimi)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="72"/>
        <source>holds if the robot is commanded to move but does not</source>
        <translation>platí, má-li robot příkaz pohybovat se, ale nepohybuje se</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="73"/>
        <source>holds once the simulated time exceeds the given seconds</source>
        <translation>platí, jakmile simulovaný čas překročí zadané sekundy</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="74"/>
        <source>holds while the robot&apos;s centre is inside the given zone</source>
        <translation>platí, dokud je střed robota uvnitř zadané zóny</translation>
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
        <translation>X11 žlutá</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="79"/>
        <source>X11 cyan</source>
        <translation>X11 azurová</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="80"/>
        <source>X11 magenta</source>
        <translation>X11 purpurová</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="81"/>
        <source>X11 white</source>
        <translation>X11 bílá</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="82"/>
        <source>X11 black</source>
        <translation>X11 černá</translation>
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
        <translation>X11 šedá</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="86"/>
        <source>X11 brown</source>
        <translation>X11 hnědá</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="87"/>
        <source>drive: the command persists until replaced</source>
        <translation>jízda: příkaz platí, dokud ho nenahradí jiný</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="88"/>
        <source>speed</source>
        <translation>rychlost</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="89"/>
        <source>forward speed, clamped to the robot&apos;s limit</source>
        <translation>rychlost vpřed, omezená na maximum robota</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="90"/>
        <source>turn</source>
        <translation>otáčení</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="91"/>
        <source>turn rate, positive = left (counter-clockwise)</source>
        <translation>rychlost otáčení, kladná = doleva (proti směru hodinových ručiček)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="92"/>
        <source>open or close the gripper</source>
        <translation>otevřít nebo zavřít chapadlo</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="93"/>
        <source>command</source>
        <translation>příkaz</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="94"/>
        <source>GRIPPER_OPEN or GRIPPER_CLOSE</source>
        <translation>GRIPPER_OPEN nebo GRIPPER_CLOSE</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="95"/>
        <source>stand still</source>
        <translation>stát na místě</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="96"/>
        <source>stand still; arbitration is suspended for the duration, then the remaining calls run</source>
        <translation>stát na místě; arbitráž je po tuto dobu pozastavena, poté se provedou zbývající volání</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="97"/>
        <source>duration</source>
        <translation>trvání</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="98"/>
        <source>like wait, for a uniformly random duration in [min, max]</source>
        <translation>jako wait, na rovnoměrně náhodnou dobu v [min, max]</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="99"/>
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="100"/>
        <source>shortest wait</source>
        <translation>nejkratší čekání</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="101"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="102"/>
        <source>longest wait</source>
        <translation>nejdelší čekání</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="103"/>
        <source>thesis §5.5: drive to the nearest green blob, speed (m/s) = 1000 × range (m) / VAR_APPROACH_BLOCK_SPEED_COEF, at most 1</source>
        <translation>práce §5.5: jet k nejbližší zelené skvrně, rychlost (m/s) = 1000 × vzdálenost (m) / VAR_APPROACH_BLOCK_SPEED_COEF, nejvýše 1</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="104"/>
        <source>like approach_block, but skips green blobs next to either colour (held by a robot, already built in)</source>
        <translation>jako approach_block, ale vynechá zelené skvrny vedle kterékoli z barev (drží je robot, už jsou zabudované)</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="105"/>
        <source>skip near</source>
        <translation>vynechat u</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="106"/>
        <source>blocks next to this colour are left alone</source>
        <translation>kostky vedle této barvy zůstanou nedotčené</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="107"/>
        <source>and near</source>
        <translation>a u</translation>
    </message>
    <message>
        <location filename="../widgets/registrytexts_catalogue.h" line="108"/>
        <source>blocks next to this colour are left alone too</source>
        <translation>i kostky vedle této barvy zůstanou nedotčené</translation>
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
        <translation>Robot, jehož senzory se zobrazují; jiného robota vyberete kliknutím v zobrazení světa</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="109"/>
        <source>Robot:</source>
        <translation>Robot:</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="124"/>
        <source>Behaviour:</source>
        <translation>Chování:</translation>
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
        <translation>Chapadlo:</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="128"/>
        <source>Travelled:</source>
        <translation>Ujeto:</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="132"/>
        <source>Beam</source>
        <translation>Paprsek</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="132"/>
        <source>Direction</source>
        <translation>Směr</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="132"/>
        <location filename="../widgets/robotinspector.cpp" line="141"/>
        <source>Range</source>
        <translation>Vzdálenost</translation>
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
        <translation>Úhel</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="26"/>
        <location filename="../widgets/robotinspector.cpp" line="135"/>
        <source>front</source>
        <translation>vpředu</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="135"/>
        <source>left</source>
        <translation>vlevo</translation>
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
        <translation>všechny</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="27"/>
        <source>back</source>
        <translation>vzadu</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="141"/>
        <source>Colour</source>
        <translation>Barva</translation>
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
        <translation>Chování</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="150"/>
        <source>Cycles</source>
        <translation>Cykly</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="150"/>
        <source>Share</source>
        <translation>Podíl</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="151"/>
        <source>How many control cycles each behaviour has had control of this robot so far (priority order)</source>
        <translation>Kolik řídicích cyklů dosud každé chování řídilo tohoto robota (v pořadí priority)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="152"/>
        <source>Behaviours</source>
        <translation>Chování</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="168"/>
        <source>(none)</source>
        <translation>(žádný)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="264"/>
        <source>click a robot in the world view</source>
        <translation>klikněte na robota v zobrazení světa</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="287"/>
        <source>(none fired yet)</source>
        <translation>(zatím se žádné nespustilo)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="287"/>
        <source>(uncontrolled)</source>
        <translation>(neřízený)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="288"/>
        <source>x %1 m, y %2 m, heading %3°</source>
        <translation>x %1 m, y %2 m, směr %3°</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="289"/>
        <source>%1 m/s (commanded %2 m/s, %3°/s)%4</source>
        <translation>%1 m/s (požadováno %2 m/s, %3°/s)%4</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="291"/>
        <source> — stalled</source>
        <translation> — zaseknutý</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="293"/>
        <source>none</source>
        <translation>žádné</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="295"/>
        <source>open</source>
        <translation>otevřené</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="295"/>
        <source>closed</source>
        <translation>zavřené</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="297"/>
        <source>, holding &apos;%1&apos;</source>
        <translation>, drží &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="299"/>
        <source>, beam broken</source>
        <translation>, paprsek přerušen</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="302"/>
        <source>%1 m, collisions: %2</source>
        <translation>%1 m, kolize: %2</translation>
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
        <translation>Sonar (žádný)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="319"/>
        <source>no laser</source>
        <translation>bez laseru</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="330"/>
        <source>Laser (none)</source>
        <translation>Laser (žádný)</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="333"/>
        <source>This robot has no camera.</source>
        <translation>Tento robot nemá kameru.</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="334"/>
        <source>The camera has noise: its blobs are not listed, because computing them here would change the run.</source>
        <translation>Kamera má šum: její bloby se nezobrazují, protože jejich výpočet zde by změnil průběh běhu.</translation>
    </message>
    <message>
        <location filename="../widgets/robotinspector.cpp" line="354"/>
        <source>Camera (none)</source>
        <translation>Kamera (žádná)</translation>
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
        <translation>simulace nedosáhla %1 s během %2 s reálného času</translation>
    </message>
    <message>
        <location filename="../app/studio/screenshotrunner.cpp" line="40"/>
        <source>the evolution failed: %1</source>
        <translation>evoluce selhala: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/screenshotrunner.cpp" line="45"/>
        <source>cannot evolve for the screenshot: %1</source>
        <translation>evoluci pro snímek obrazovky nelze spustit: %1</translation>
    </message>
    <message>
        <location filename="../app/studio/screenshotrunner.cpp" line="89"/>
        <source>nothing to grab: the window asked for could not be made (see the messages above)</source>
        <translation>není co zachytit: požadované okno se nepodařilo vytvořit (viz zprávy výše)</translation>
    </message>
    <message>
        <location filename="../app/studio/screenshotrunner.cpp" line="99"/>
        <source>cannot write the screenshot &apos;%1&apos;</source>
        <translation>snímek obrazovky &apos;%1&apos; nelze zapsat</translation>
    </message>
    <message>
        <location filename="../app/studio/screenshotrunner.cpp" line="102"/>
        <source>screenshot of %1 s written to %2 (%3 x %4)</source>
        <translation>snímek obrazovky v čase %1 s zapsán do %2 (%3 x %4)</translation>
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
        <translation>Simulace</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="52"/>
        <location filename="../widgets/simcontrols.cpp" line="158"/>
        <source>&amp;Play</source>
        <translation>&amp;Spustit</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="54"/>
        <location filename="../widgets/simcontrols.cpp" line="159"/>
        <source>Play (F5)</source>
        <translation>Spustit (F5)</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="55"/>
        <source>&amp;Step</source>
        <translation>&amp;Krok</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="57"/>
        <source>Pause and advance one control cycle (F6)</source>
        <translation>Pozastavit a posunout o jeden řídicí cyklus (F6)</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="58"/>
        <source>&amp;Reset</source>
        <translation>&amp;Resetovat</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="60"/>
        <source>Start the trial again at time 0 (Shift+F5)</source>
        <translation>Spustit pokus znovu od času 0 (Shift+F5)</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="62"/>
        <source>S&amp;lower</source>
        <translation>Po&amp;maleji</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="64"/>
        <source>&amp;Faster</source>
        <translation>R&amp;ychleji</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="66"/>
        <source> Speed </source>
        <translation> Rychlost </translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="72"/>
        <source>Simulation speed: multiples of real time (the world&apos;s interval_real per step), or as fast as possible (Ctrl+[ slower, Ctrl+] faster)</source>
        <translation>Rychlost simulace: násobky reálného času (interval_real světa na krok) nebo co nejrychleji (Ctrl+[ pomaleji, Ctrl+] rychleji)</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="80"/>
        <source>Simulated time</source>
        <translation>Simulovaný čas</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="84"/>
        <source>Measured simulated seconds per wall-clock second</source>
        <translation>Naměřené simulované sekundy za sekundu reálného času</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="158"/>
        <source>&amp;Pause</source>
        <translation>&amp;Pozastavit</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="159"/>
        <source>Pause (F5)</source>
        <translation>Pozastavit (F5)</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="170"/>
        <source>trial over</source>
        <translation>pokus skončil</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="172"/>
        <source>paused</source>
        <translation>pozastaveno</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="174"/>
        <source>running</source>
        <translation>běží</translation>
    </message>
    <message>
        <location filename="../widgets/simcontrols.cpp" line="176"/>
        <source>%1× real time</source>
        <translation>%1× reálný čas</translation>
    </message>
</context>
<context>
    <name>bebal::SymbolCatalog</name>
    <message>
        <location filename="../widgets/symbolcatalog.cpp" line="182"/>
        <source>%1 (no constraints)</source>
        <translation>%1 (bez omezení)</translation>
    </message>
</context>
<context>
    <name>bebal::TimelinePanel</name>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="19"/>
        <source>Zoom In</source>
        <translation>Přiblížit</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="20"/>
        <source>Zoom in on the timeline (Ctrl+wheel over it zooms around the mouse)</source>
        <translation>Přiblížit časovou osu (Ctrl+kolečko nad ní přibližuje kolem myši)</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="21"/>
        <source>Zoom Out</source>
        <translation>Oddálit</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="22"/>
        <source>Zoom out of the timeline</source>
        <translation>Oddálit časovou osu</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="23"/>
        <source>Whole Trial</source>
        <translation>Celý pokus</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="24"/>
        <source>Fit the whole trial so far into the width, and keep it fitted while it grows</source>
        <translation>Zobrazit celý dosavadní pokus na šířku a udržovat ho tak, dokud roste</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="25"/>
        <source>Follow</source>
        <translation>Sledovat</translation>
    </message>
    <message>
        <location filename="../widgets/timelinepanel.cpp" line="28"/>
        <source>Keep the cursor (the moment the world view shows) in sight while the trial plays</source>
        <translation>Udržovat kurzor (okamžik, který ukazuje pohled na svět) v záběru, dokud pokus běží</translation>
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
        <translation>Žádné chování neřídilo: podmínky žádného kandidáta neplatily.</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="315"/>
        <source>No behaviour had control (the robot has finished, or no controller drives it).</source>
        <translation>Žádné chování neřídilo (robot skončil nebo ho neřídí žádný ovladač).</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="317"/>
        <source>Behaviour: %1 — it fired: its conditions held:</source>
        <translation>Chování: %1 — spustilo se: jeho podmínky platily:</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="322"/>
        <source>  (the conditions of %1, of higher priority, did not hold)</source>
        <translation>  (podmínky %1 s vyšší prioritou neplatily)</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="324"/>
        <source>Behaviour: %1 — it kept control from an earlier cycle (a wait, or custom code still running); its conditions were not checked.</source>
        <translation>Chování: %1 — řídilo dál z předchozího cyklu (čekání nebo ještě běžící vlastní kód); jeho podmínky se nekontrolovaly.</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="327"/>
        <source>This stretch: %1–%2 s, cycles %3–%4.</source>
        <translation>Tento úsek: %1–%2 s, cykly %3–%4.</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="331"/>
        <source>Click to show the trial at this moment.</source>
        <translation>Kliknutím zobrazíte pokus v tomto okamžiku.</translation>
    </message>
    <message>
        <location filename="../widgets/timelineview.cpp" line="357"/>
        <source>Play the trial: each robot&apos;s behaviours appear here, cycle by cycle.</source>
        <translation>Spusťte pokus: chování každého robota se zde zobrazí cyklus po cyklu.</translation>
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
        <translation>%1 s · doručené kostky: %2 · kolize: %3</translation>
    </message>
    <message>
        <location filename="../widgets/trialstatus.cpp" line="30"/>
        <source> · fitness: %1</source>
        <translation> · fitness: %1</translation>
    </message>
    <message>
        <location filename="../widgets/trialstatus.cpp" line="41"/>
        <source>Simulated time, blocks delivered (NR_OF_BLOCKS_DROPPED), collisions (COLLISIONS) and what FITNESS %1 gives for the trial so far: the evolution&apos;s score if the trial ended now. Distance travelled: %2 m.</source>
        <translation>Simulovaný čas, doručené kostky (NR_OF_BLOCKS_DROPPED), kolize (COLLISIONS) a hodnota FITNESS %1 pro dosavadní pokus: skóre evoluce, kdyby pokus skončil teď. Ujetá vzdálenost: %2 m.</translation>
    </message>
    <message>
        <location filename="../widgets/trialstatus.cpp" line="45"/>
        <source>Simulated time, blocks delivered (NR_OF_BLOCKS_DROPPED) and collisions (COLLISIONS); the project has no experiment FITNESS to show. Distance travelled: %1 m.</source>
        <translation>Simulovaný čas, doručené kostky (NR_OF_BLOCKS_DROPPED) a kolize (COLLISIONS); projekt nemá FITNESS experimentu k zobrazení. Ujetá vzdálenost: %1 m.</translation>
    </message>
</context>
<context>
    <name>bebal::TrialVideo</name>
    <message>
        <location filename="../widgets/trialvideo.cpp" line="32"/>
        <source>nothing to film: no trial is loaded</source>
        <translation>není co natočit: není načten žádný pokus</translation>
    </message>
    <message>
        <location filename="../widgets/trialvideo.cpp" line="34"/>
        <source>the speed must be more than 0 and at most 1000 simulated seconds per video second, not %1</source>
        <translation>rychlost musí být větší než 0 a nejvýše 1000 simulovaných sekund za sekundu videa, ne %1</translation>
    </message>
    <message>
        <location filename="../widgets/trialvideo.cpp" line="37"/>
        <source>say how many simulated seconds to film: the trial has no time limit (MAX_SIM_TIME or --time)</source>
        <translation>zadejte, kolik simulovaných sekund natočit: pokus nemá časový limit (MAX_SIM_TIME nebo --time)</translation>
    </message>
    <message>
        <location filename="../widgets/trialvideo.cpp" line="92"/>
        <source>the controller failed at %1 s: %2</source>
        <translation>řídicí systém selhal v čase %1 s: %2</translation>
    </message>
    <message>
        <location filename="../widgets/trialvideo.cpp" line="108"/>
        <source>%1 s · blocks delivered: %2 · collisions: %3</source>
        <translation>%1 s · doručené kostky: %2 · kolize: %3</translation>
    </message>
    <message>
        <location filename="../widgets/trialvideo.cpp" line="123"/>
        <source>cancelled after %1 of %2 frames; %3 was removed</source>
        <translation>zrušeno po %1 z %2 snímků; soubor %3 byl odstraněn</translation>
    </message>
</context>
<context>
    <name>bebal::VariableTable</name>
    <message>
        <location filename="../widgets/variabletable.cpp" line="24"/>
        <source>Filter variables…</source>
        <translation>Filtrovat proměnné…</translation>
    </message>
</context>
<context>
    <name>bebal::VariableTableModel</name>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="71"/>
        <source>%1 of &apos;%2&apos; must be a number, not &apos;%3&apos;</source>
        <translation>%1 proměnné &apos;%2&apos; musí být číslo, ne &apos;%3&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="75"/>
        <source>%1 of &apos;%2&apos; must be a finite number, not &apos;%3&apos;</source>
        <translation>%1 proměnné &apos;%2&apos; musí být konečné číslo, ne &apos;%3&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="85"/>
        <source>the value</source>
        <translation>hodnota</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="89"/>
        <source>the value %1 of &apos;%2&apos; is outside its gene range [%3, %4]; widen the range first</source>
        <translation>hodnota %1 proměnné &apos;%2&apos; je mimo rozsah jejího genu [%3, %4]; nejprve rozsah rozšiřte</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="114"/>
        <source>open an experiment (.exp) to make &apos;%1&apos; a gene</source>
        <translation>chcete-li z &apos;%1&apos; udělat gen, otevřete experiment (.exp)</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="129"/>
        <source>make &apos;%1&apos; a gene before setting its range</source>
        <translation>před nastavením rozsahu udělejte z &apos;%1&apos; gen</translation>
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
        <translation>minimum %1 proměnné &apos;%2&apos; je nad její hodnotou %3; rozsah genu musí obsahovat jeho hodnotu</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="147"/>
        <source>the max %1 of &apos;%2&apos; is below its value %3; a gene&apos;s range must contain its value</source>
        <translation>maximum %1 proměnné &apos;%2&apos; je pod její hodnotou %3; rozsah genu musí obsahovat jeho hodnotu</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="263"/>
        <source>Open an experiment (.exp) to choose genes.</source>
        <translation>Geny vyberete po otevření experimentu (.exp).</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="265"/>
        <source>Genes are evolved by the genetic algorithm within [min, max].</source>
        <translation>Genetický algoritmus vyvíjí geny v rozsahu [min, max].</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="267"/>
        <source>Make the variable a gene to set its range.</source>
        <translation>Chcete-li nastavit rozsah, udělejte z proměnné gen.</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="300"/>
        <source>Name</source>
        <translation>Název</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="302"/>
        <source>Value</source>
        <translation>Hodnota</translation>
    </message>
    <message>
        <location filename="../widgets/variabletablemodel.cpp" line="304"/>
        <source>Gene</source>
        <translation>Gen</translation>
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
        <translation>Paprsky sonaru a laseru</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="28"/>
        <source>Export</source>
        <translation>Exportovat</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="28"/>
        <source>Cancel</source>
        <translation>Zrušit</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="31"/>
        <location filename="../widgets/videoexportdialog.cpp" line="188"/>
        <source>Export Video</source>
        <translation>Exportovat video</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="36"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="44"/>
        <source> frames/s</source>
        <translation> snímků/s</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="47"/>
        <source> × real time</source>
        <translation> × reálný čas</translation>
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
        <translation>.mp4 se zapisuje kodekem H.264 (avc1) nebo MPEG-4 (mp4v), .avi kodekem Motion JPEG (MJPG) nebo Xvid: použije se první, který dokáže zakódovat OpenCV na tomto počítači.</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="63"/>
        <source>Browse…</source>
        <translation>Procházet…</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="73"/>
        <source>File:</source>
        <translation>Soubor:</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="74"/>
        <source>Size:</source>
        <translation>Velikost:</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="75"/>
        <source>Frame rate:</source>
        <translation>Snímková frekvence:</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="76"/>
        <source>Speed:</source>
        <translation>Rychlost:</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="77"/>
        <source>Length:</source>
        <translation>Délka:</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="136"/>
        <source>the width and height must be even numbers of pixels (the encoders need them so)</source>
        <translation>šířka a výška musí být sudé počty pixelů (kodéry to vyžadují)</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="143"/>
        <source>rendering %1 frames to %2 …</source>
        <translation>vykresluje se %1 snímků do %2 …</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="179"/>
        <source>cancelling …</source>
        <translation>ruší se …</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="187"/>
        <source>AVI videos (*.avi)</source>
        <translation>Videa AVI (*.avi)</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="187"/>
        <source>MP4 videos (*.mp4)</source>
        <translation>Videa MP4 (*.mp4)</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="188"/>
        <source>MP4 videos (*.mp4);;AVI videos (*.avi)</source>
        <translation>Videa MP4 (*.mp4);;Videa AVI (*.avi)</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="205"/>
        <source>wrote %1: %2 frames of %3 × %4 at %5 frames/s, codec %6, %7 s simulated</source>
        <translation>zapsáno %1: %2 snímků o rozměrech %3 × %4 při %5 snímků/s, kodek %6, %7 s simulovaného času</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="223"/>
        <source>Stop</source>
        <translation>Zastavit</translation>
    </message>
    <message>
        <location filename="../widgets/videoexportdialog.cpp" line="223"/>
        <source>Close</source>
        <translation>Zavřít</translation>
    </message>
</context>
<context>
    <name>bebal::WatchPanel</name>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="23"/>
        <source>A metric, the fitness so far, a variable, or a reading of the selected robot</source>
        <translation>Metrika, dosavadní fitness, proměnná nebo údaj vybraného robota</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="24"/>
        <source>Watch</source>
        <translation>Sledovat</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="25"/>
        <source>Plot the chosen quantity over simulated time (at most %1 at once)</source>
        <translation>Vykreslit zvolenou veličinu v simulovaném čase (nejvýše %1 najednou)</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="26"/>
        <source>Clear</source>
        <translation>Vymazat</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="27"/>
        <source>Remove every watch</source>
        <translation>Odstranit všechny sledované veličiny</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="36"/>
        <source>simulated time [s]</source>
        <translation>simulovaný čas [s]</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="86"/>
        <source>fitness so far</source>
        <translation>dosavadní fitness</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="91"/>
        <source>%1: speed [m/s]</source>
        <translation>%1: rychlost [m/s]</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="92"/>
        <source>%1: distance travelled [m]</source>
        <translation>%1: ujetá vzdálenost [m]</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="93"/>
        <source>%1: collisions</source>
        <translation>%1: kolize</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="95"/>
        <source>%1: sonar beam %2 [m]</source>
        <translation>%1: paprsek sonaru %2 [m]</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="97"/>
        <source>front</source>
        <translation>vpředu</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="97"/>
        <source>left</source>
        <translation>vlevo</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="97"/>
        <source>right</source>
        <translation>vpravo</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="97"/>
        <source>all</source>
        <translation>všechny</translation>
    </message>
    <message>
        <location filename="../widgets/watchpanel.cpp" line="99"/>
        <source>%1: laser minimum, %2 [m]</source>
        <translation>%1: minimum laseru, %2 [m]</translation>
    </message>
</context>
<context>
    <name>bebal::WorldPainter</name>
    <message>
        <location filename="../widgets/worldpainter.cpp" line="197"/>
        <source>No world loaded
Open an experiment folder, .exp, .xml, .world or .cfg file (Ctrl+O)</source>
        <translation>Není načten žádný svět
Otevřete složku experimentu nebo soubor .exp, .xml, .world či .cfg (Ctrl+O)</translation>
    </message>
    <message>
        <location filename="../widgets/worldpainter.cpp" line="519"/>
        <source>(idle)</source>
        <translation>(nečinný)</translation>
    </message>
    <message>
        <location filename="../widgets/worldpainter.cpp" line="520"/>
        <source>%1 (uncontrolled)</source>
        <translation>%1 (neřízený)</translation>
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
        <translation>Zobrazení světa</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="63"/>
        <source>&amp;Trails</source>
        <translation>&amp;Stopy</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="63"/>
        <source>Show the robots&apos; trails</source>
        <translation>Zobrazit stopy robotů</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="67"/>
        <source>Sensor &amp;rays</source>
        <translation>&amp;Paprsky senzorů</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="67"/>
        <source>Show sonar and laser rays</source>
        <translation>Zobrazit paprsky sonaru a laseru</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="71"/>
        <source>&amp;Follow robot</source>
        <translation>S&amp;ledovat robota</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="71"/>
        <source>Keep the selected robot in the centre</source>
        <translation>Udržovat vybraného robota uprostřed</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="74"/>
        <source>Zoom &amp;in</source>
        <translation>Př&amp;iblížit</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="74"/>
        <source>Zoom in</source>
        <translation>Přiblížit</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="77"/>
        <source>Zoom &amp;out</source>
        <translation>&amp;Oddálit</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="77"/>
        <source>Zoom out</source>
        <translation>Oddálit</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="80"/>
        <source>&amp;Whole world</source>
        <translation>&amp;Celý svět</translation>
    </message>
    <message>
        <location filename="../widgets/worldview.cpp" line="80"/>
        <source>Show the world file&apos;s initial view</source>
        <translation>Zobrazit počáteční pohled ze souboru světa</translation>
    </message>
</context>
<context>
    <name>bebal::XmlSourceView</name>
    <message>
        <location filename="../widgets/xmlsourceview.cpp" line="85"/>
        <location filename="../widgets/xmlsourceview.cpp" line="141"/>
        <source>Editing: the text is applied when you pause typing.</source>
        <translation>Úpravy: text se použije, když přestanete psát.</translation>
    </message>
    <message>
        <location filename="../widgets/xmlsourceview.cpp" line="130"/>
        <source>line %1, column %2: %3</source>
        <translation>řádek %1, sloupec %2: %3</translation>
    </message>
    <message>
        <location filename="../widgets/xmlsourceview.cpp" line="139"/>
        <source>The XML does not parse; the behaviours keep their last valid state until it does.</source>
        <translation>XML nelze zpracovat; chování si ponechají poslední platný stav, dokud se to nezmění.</translation>
    </message>
</context>
<context>
    <name>bebal::XmlTextEdit</name>
    <message>
        <location filename="../widgets/xmltextedit.cpp" line="115"/>
        <source>warning: %1</source>
        <translation>varování: %1</translation>
    </message>
</context>
</TS>
