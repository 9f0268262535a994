<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>SessionReport</name>
    <message>
        <source>green</source>
        <translation>grün</translation>
    </message>
    <message>
        <source>amber</source>
        <translation>gelb</translation>
    </message>
    <message>
        <source>red</source>
        <translation>rot</translation>
    </message>
    <message>
        <source>quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>status: &lt;b&gt;%1&lt;/b&gt;</source>
        <translation>Status: &lt;b&gt;%1&lt;/b&gt;</translation>
    </message>
    <message>
        <source>verdict: %1</source>
        <translation>Bewertung: %1</translation>
    </message>
    <message>
        <source>%1: the stored image cannot be decoded.</source>
        <translation>%1: Das gespeicherte Bild kann nicht dekodiert werden.</translation>
    </message>
    <message>
        <source>drillcal session report</source>
        <translation>drillcal-Sitzungsbericht</translation>
    </message>
    <message>
        <source>cell</source>
        <translation>Zelle</translation>
    </message>
    <message>
        <source>workpiece</source>
        <translation>Werkstück</translation>
    </message>
    <message>
        <source>operator</source>
        <translation>Bediener</translation>
    </message>
    <message>
        <source>software version</source>
        <translation>Softwareversion</translation>
    </message>
    <message>
        <source>%1 (session)  ·  report by drillcal %2</source>
        <translation>%1 (Sitzung)  ·  Bericht von drillcal %2</translation>
    </message>
    <message>
        <source>session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source>%1  ·  created %2</source>
        <translation>%1  ·  erstellt %2</translation>
    </message>
    <message>
        <source>status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>file</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>SHA-256 of the file</source>
        <translation>SHA-256 der Datei</translation>
    </message>
    <message>
        <source>notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <source>Calibration in use</source>
        <translation>Verwendete Kalibrierung</translation>
    </message>
    <message>
        <source>This session stores no head calibration (no base detection was run).</source>
        <translation>Diese Sitzung enthält keine Kopfkalibrierung (es wurde keine Basiserkennung ausgeführt).</translation>
    </message>
    <message>
        <source>from %1, dated %2</source>
        <translation>aus %1, vom %2</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Schritte</translation>
    </message>
    <message>
        <source>Audit log</source>
        <translation>Prüfprotokoll</translation>
    </message>
    <message>
        <source>%1 entries, %2 override(s) or acceptance(s).</source>
        <translation>%1 Einträge, %2 Übersteuerung(en) oder Annahme(n).</translation>
    </message>
    <message>
        <source>End of the report of session %1.</source>
        <translation>Ende des Berichts der Sitzung %1.</translation>
    </message>
    <message>
        <source>drillcal session report · %1 · %2</source>
        <translation>drillcal-Sitzungsbericht · %1 · %2</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
</context>
</TS>
