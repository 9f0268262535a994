<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>CompareView</name>
    <message>
        <source>least squares (lsq)</source>
        <translation>kleinste Quadrate (lsq)</translation>
    </message>
    <message>
        <source>direct</source>
        <translation>direkt</translation>
    </message>
    <message>
        <source>two-hole</source>
        <translation>Zweilochverfahren</translation>
    </message>
    <message>
        <source>newest result of any method</source>
        <translation>neuestes Ergebnis jedes Verfahrens</translation>
    </message>
    <message>
        <source>Session A</source>
        <translation>Sitzung A</translation>
    </message>
    <message>
        <source>Session B</source>
        <translation>Sitzung B</translation>
    </message>
    <message>
        <source>B - A</source>
        <translation>B - A</translation>
    </message>
    <message>
        <source>role</source>
        <translation>Rolle</translation>
    </message>
    <message>
        <source>|d| A (mm)</source>
        <translation>|d| A (mm)</translation>
    </message>
    <message>
        <source>|d| B (mm)</source>
        <translation>|d| B (mm)</translation>
    </message>
    <message>
        <source>B - A (mm)</source>
        <translation>B - A (mm)</translation>
    </message>
    <message>
        <source>Session &amp;A:</source>
        <translation>Sitzung &amp;A:</translation>
    </message>
    <message>
        <source>Session &amp;B:</source>
        <translation>Sitzung &amp;B:</translation>
    </message>
    <message>
        <source>Me&amp;thod:</source>
        <translation>Ve&amp;rfahren:</translation>
    </message>
    <message>
        <source>Compensation frame actual_from_nominal (mm, deg)</source>
        <translation>Kompensationsrahmen actual_from_nominal (mm, deg)</translation>
    </message>
    <message>
        <source>Calibration parameters</source>
        <translation>Kalibrierparameter</translation>
    </message>
    <message>
        <source>Per-hole residuals |measured - C nominal|</source>
        <translation>Residuen je Bohrung |gemessen - C nominal|</translation>
    </message>
    <message>
        <source>Choose two sessions (in the library: select two rows and press Ctrl+M).</source>
        <translation>Wählen Sie zwei Sitzungen (in der Bibliothek: zwei Zeilen markieren und Strg+M drücken).</translation>
    </message>
    <message>
        <source>Choose two sessions.</source>
        <translation>Wählen Sie zwei Sitzungen.</translation>
    </message>
    <message>
        <source>Cannot compare: %1</source>
        <translation>Vergleich nicht möglich: %1</translation>
    </message>
    <message>
        <source>A: result %1 (%2, %3) of %4 &amp;middot; B: result %5 (%6, %7) of %8&lt;br&gt;A&lt;sup&gt;-1&lt;/sup&gt;&amp;middot;B moves by &lt;b&gt;%9 mm&lt;/b&gt; and turns by &lt;b&gt;%10 deg&lt;/b&gt;.</source>
        <translation>A: Ergebnis %1 (%2, %3) vom %4 &amp;middot; B: Ergebnis %5 (%6, %7) vom %8&lt;br&gt;A&lt;sup&gt;-1&lt;/sup&gt;&amp;middot;B verschiebt um &lt;b&gt;%9 mm&lt;/b&gt; und dreht um &lt;b&gt;%10 deg&lt;/b&gt;.</translation>
    </message>
    <message>
        <source>fit</source>
        <translation>Ausgleich</translation>
    </message>
    <message>
        <source>check</source>
        <translation>Kontrolle</translation>
    </message>
    <message>
        <source>pixel scale (px/mm)</source>
        <translation>Pixelmaßstab (px/mm)</translation>
    </message>
    <message>
        <source>spindle x (visual mm)</source>
        <translation>Spindel x (visuelle mm)</translation>
    </message>
    <message>
        <source>spindle y (visual mm)</source>
        <translation>Spindel y (visuelle mm)</translation>
    </message>
    <message>
        <source>camera rotation theta (deg)</source>
        <translation>Kameradrehung theta (deg)</translation>
    </message>
    <message>
        <source>laser beam angle (deg)</source>
        <translation>Laser-Strahlwinkel (deg)</translation>
    </message>
    <message>
        <source>laser zero s_z0 (mm)</source>
        <translation>Laser-Nullpunkt s_z0 (mm)</translation>
    </message>
    <message>
        <source>not stored</source>
        <translation>nicht gespeichert</translation>
    </message>
    <message>
        <source>X (mm)</source>
        <translation>X (mm)</translation>
    </message>
    <message>
        <source>Y (mm)</source>
        <translation>Y (mm)</translation>
    </message>
    <message>
        <source>Z (mm)</source>
        <translation>Z (mm)</translation>
    </message>
    <message>
        <source>A (deg)</source>
        <translation>A (deg)</translation>
    </message>
    <message>
        <source>B (deg)</source>
        <translation>B (deg)</translation>
    </message>
    <message>
        <source>C (deg)</source>
        <translation>C (deg)</translation>
    </message>
</context>
<context>
    <name>HeadCheckView</name>
    <message>
        <source>head checks</source>
        <translation>Kopfprüfungen</translation>
    </message>
    <message>
        <source>Western Electric rule broken</source>
        <translation>Western-Electric-Regel verletzt</translation>
    </message>
    <message>
        <source>centre line</source>
        <translation>Mittellinie</translation>
    </message>
    <message>
        <source>control limits (mean +/- 3 sigma of the first 20)</source>
        <translation>Eingriffsgrenzen (Mittelwert +/- 3 Sigma der ersten 20)</translation>
    </message>
    <message>
        <source>check (oldest first)</source>
        <translation>Prüfung (älteste zuerst)</translation>
    </message>
    <message>
        <source>Checked (UTC)</source>
        <translation>Geprüft (UTC)</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Bediener</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>Pixel scale</source>
        <translation>Pixelmaßstab</translation>
    </message>
    <message>
        <source>Spindle offset</source>
        <translation>Spindelversatz</translation>
    </message>
    <message>
        <source>Camera rotation</source>
        <translation>Kameradrehung</translation>
    </message>
    <message>
        <source>Laser zero</source>
        <translation>Laser-Nullpunkt</translation>
    </message>
    <message>
        <source>Rules (this value)</source>
        <translation>Regeln (dieser Wert)</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>&amp;Cell:</source>
        <translation>&amp;Zelle:</translation>
    </message>
    <message>
        <source>&amp;Value:</source>
        <translation>&amp;Wert:</translation>
    </message>
    <message>
        <source>No sessions folder chosen.</source>
        <translation>Kein Sitzungsordner gewählt.</translation>
    </message>
    <message>
        <source>Reading the head checks of %1 ...</source>
        <translation>Kopfprüfungen aus %1 werden gelesen ...</translation>
    </message>
    <message>
        <source>No head checks in %1 (drillcal-cli headcheck stores them there).</source>
        <translation>Keine Kopfprüfungen in %1 (drillcal-cli headcheck legt sie dort ab).</translation>
    </message>
    <message>
        <source>%1 checks of cell %2; %3: centre %4, limits %5 .. %6 (mean +/- 3 sigma of the first %7); %8 point(s) break a Western Electric rule.</source>
        <translation>%1 Prüfungen der Zelle %2; %3: Mitte %4, Grenzen %5 .. %6 (Mittelwert +/- 3 Sigma der ersten %7); %8 Punkt(e) verletzen eine Western-Electric-Regel.</translation>
    </message>
    <message>
        <source>%1 checks of cell %2; %3: %4.</source>
        <translation>%1 Prüfungen der Zelle %2; %3: %4.</translation>
    </message>
    <message>
        <source>rule %1: %2</source>
        <translation>Regel %1: %2</translation>
    </message>
    <message>
        <source>did not finish</source>
        <translation>nicht abgeschlossen</translation>
    </message>
    <message>
        <source>within</source>
        <translation>innerhalb</translation>
    </message>
    <message>
        <source>drift</source>
        <translation>Drift</translation>
    </message>
    <message>
        <source>not judged</source>
        <translation>nicht bewertet</translation>
    </message>
</context>
<context>
    <name>LibraryPanel</name>
    <message>
        <source>search all columns</source>
        <translation>alle Spalten durchsuchen</translation>
    </message>
    <message>
        <source>any cell</source>
        <translation>jede Zelle</translation>
    </message>
    <message>
        <source>any workpiece</source>
        <translation>jedes Werkstück</translation>
    </message>
    <message>
        <source>any operator</source>
        <translation>jeder Bediener</translation>
    </message>
    <message>
        <source>any verdict</source>
        <translation>jede Bewertung</translation>
    </message>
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
        <source>&amp;From</source>
        <translation>&amp;Von</translation>
    </message>
    <message>
        <source>&amp;To</source>
        <translation>B&amp;is</translation>
    </message>
    <message>
        <source>Cl&amp;ear filters</source>
        <translation>Filter &amp;löschen</translation>
    </message>
    <message>
        <source>Folder</source>
        <translation>Ordner</translation>
    </message>
    <message>
        <source>Plant database</source>
        <translation>Werksdatenbank</translation>
    </message>
    <message>
        <source>Folder: the session files of one folder. Plant database: every cell&apos;s sessions in the plant library (Settings &gt; Plant library), read-only.</source>
        <translation>Ordner: die Sitzungsdateien eines Ordners. Werksdatenbank: die Sitzungen aller Zellen in der Werksbibliothek (Einstellungen &gt; Werksbibliothek), nur lesend.</translation>
    </message>
    <message>
        <source>&amp;Search:</source>
        <translation>&amp;Suche:</translation>
    </message>
    <message>
        <source>So&amp;urce:</source>
        <translation>&amp;Quelle:</translation>
    </message>
    <message>
        <source>Ce&amp;ll:</source>
        <translation>&amp;Zelle:</translation>
    </message>
    <message>
        <source>&amp;Workpiece:</source>
        <translation>&amp;Werkstück:</translation>
    </message>
    <message>
        <source>O&amp;perator:</source>
        <translation>&amp;Bediener:</translation>
    </message>
    <message>
        <source>&amp;Verdict:</source>
        <translation>Bewe&amp;rtung:</translation>
    </message>
    <message>
        <source>Fol&amp;der...</source>
        <translation>&amp;Ordner...</translation>
    </message>
    <message>
        <source>Choose the folder that holds the session files (*.drillcal).</source>
        <translation>Wählen Sie den Ordner mit den Sitzungsdateien (*.drillcal).</translation>
    </message>
    <message>
        <source>Refresh (F5)</source>
        <translation>Aktualisieren (F5)</translation>
    </message>
    <message>
        <source>&amp;Open session</source>
        <translation>Sitzung ö&amp;ffnen</translation>
    </message>
    <message>
        <source>Co&amp;mpare selected (Ctrl+M)</source>
        <translation>Auswahl ver&amp;gleichen (Strg+M)</translation>
    </message>
    <message>
        <source>T&amp;rend of this cell/workpiece</source>
        <translation>Verl&amp;auf Zelle/Werkstück</translation>
    </message>
    <message>
        <source>Folder of session files</source>
        <translation>Ordner der Sitzungsdateien</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a folder: choose the folder that holds the session files.</source>
        <translation>&apos;%1&apos; ist kein Ordner: wählen Sie den Ordner mit den Sitzungsdateien.</translation>
    </message>
    <message>
        <source>No plant database set: enter its URI in Settings &gt; Plant library.</source>
        <translation>Keine Werksdatenbank eingestellt: geben Sie ihre URI unter Einstellungen &gt; Werksbibliothek ein.</translation>
    </message>
    <message>
        <source>Reading the plant database %1 ...</source>
        <translation>Werksdatenbank %1 wird gelesen ...</translation>
    </message>
    <message>
        <source>Reading %1 ...</source>
        <translation>%1 wird gelesen ...</translation>
    </message>
    <message>
        <source>%1 of %2 sessions in the plant database %3 (read-only)</source>
        <translation>%1 von %2 Sitzungen in der Werksdatenbank %3 (nur lesend)</translation>
    </message>
    <message>
        <source> (%1 cannot be read)</source>
        <translation> (%1 nicht lesbar)</translation>
    </message>
    <message>
        <source>No session folder chosen.</source>
        <translation>Kein Sitzungsordner gewählt.</translation>
    </message>
    <message>
        <source>%1 of %2 session files in %3</source>
        <translation>%1 von %2 Sitzungsdateien in %3</translation>
    </message>
    <message>
        <source>Load &amp;more</source>
        <translation>&amp;Mehr laden</translation>
    </message>
    <message>
        <source>Loads the next older sessions of the plant database that match the filters.</source>
        <translation>Lädt die nächsten älteren Sitzungen der Werksdatenbank, die zu den Filtern passen.</translation>
    </message>
    <message>
        <source>; the newest %1 of the %2 that match are loaded</source>
        <translation>; die neuesten %1 der %2 passenden sind geladen</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>(bad URI)</source>
        <translation>(ungültige URI)</translation>
    </message>
    <message>
        <source>plant database: %1</source>
        <translation>Werksdatenbank: %1</translation>
    </message>
    <message>
        <source>plant database unreachable: %1</source>
        <translation>Werksdatenbank nicht erreichbar: %1</translation>
    </message>
    <message>
        <source>From the plant database (read-only copy), published by %1 from %2, revision %3.</source>
        <translation>Aus der Werksdatenbank (schreibgeschützte Kopie), veröffentlicht von %1 aus %2, Revision %3.</translation>
    </message>
    <message>
        <source> Its %1 images were not published: the image views are empty.</source>
        <translation> Ihre %1 Bilder wurden nicht veröffentlicht: die Bildansichten sind leer.</translation>
    </message>
    <message>
        <source>Position calibration</source>
        <translation>Positionskalibrierung</translation>
    </message>
    <message>
        <source>Direction calibration</source>
        <translation>Richtungskalibrierung</translation>
    </message>
    <message>
        <source>Laser calibration</source>
        <translation>Laserkalibrierung</translation>
    </message>
    <message>
        <source>Laser zeroing</source>
        <translation>Laser-Nullabgleich</translation>
    </message>
    <message>
        <source>Base detection</source>
        <translation>Basiserkennung</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <source>modelled by the virtual cell</source>
        <translation>von der virtuellen Zelle modelliert</translation>
    </message>
    <message>
        <source>measured wall time</source>
        <translation>gemessene Laufzeit</translation>
    </message>
    <message>
        <source>modelled and measured steps mixed</source>
        <translation>modellierte und gemessene Schritte gemischt</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Cycle time&lt;/b&gt;: not recorded.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Taktzeit&lt;/b&gt;: nicht aufgezeichnet.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Cycle time&lt;/b&gt;: %1 s (%2).&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Taktzeit&lt;/b&gt;: %1 s (%2).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;table cellpadding=&apos;2&apos;&gt;&lt;tr&gt;&lt;th align=&apos;left&apos;&gt;datum hole&lt;/th&gt;&lt;th align=&apos;left&apos;&gt;observation&lt;/th&gt;&lt;th align=&apos;right&apos;&gt;time s&lt;/th&gt;&lt;/tr&gt;</source>
        <translation>&lt;table cellpadding=&apos;2&apos;&gt;&lt;tr&gt;&lt;th align=&apos;left&apos;&gt;Bezugsbohrung&lt;/th&gt;&lt;th align=&apos;left&apos;&gt;Beobachtung&lt;/th&gt;&lt;th align=&apos;right&apos;&gt;Zeit s&lt;/th&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>&lt;tr&gt;&lt;td&gt;after the last hole&lt;/td&gt;&lt;td&gt;&lt;/td&gt;&lt;td align=&apos;right&apos;&gt;%1&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;tr&gt;&lt;td&gt;nach der letzten Bohrung&lt;/td&gt;&lt;td&gt;&lt;/td&gt;&lt;td align=&apos;right&apos;&gt;%1&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
</context>
<context>
    <name>ResolvePanel</name>
    <message>
        <source>Re-solve the base detection (Ctrl+R)</source>
        <translation>Basiserkennung neu berechnen (Strg+R)</translation>
    </message>
    <message>
        <source>least squares (lsq)</source>
        <translation>kleinste Quadrate (lsq)</translation>
    </message>
    <message>
        <source>direct, three holes</source>
        <translation>direkt, drei Bohrungen</translation>
    </message>
    <message>
        <source>two-hole with surface normal</source>
        <translation>Zweilochverfahren mit Flächennormale</translation>
    </message>
    <message>
        <source>Per-axis 1-sigma uncertainty of each measured hole; 0 switches the uncertainty and the predicted program-hole errors off.</source>
        <translation>1-Sigma-Unsicherheit je Achse jeder gemessenen Bohrung; 0 schaltet die Unsicherheit und die vorhergesagten Fehler an den Programmbohrungen ab.</translation>
    </message>
    <message>
        <source>Robust &amp;loss (lsq only)</source>
        <translation>R&amp;obuste Verlustfunktion (nur lsq)</translation>
    </message>
    <message>
        <source>Ceres refinement of the least-squares frame with a robust loss.</source>
        <translation>Ceres-Verfeinerung des Rahmens aus kleinsten Quadraten mit robuster Verlustfunktion.</translation>
    </message>
    <message>
        <source>Error at the &amp;program&apos;s holes</source>
        <translation>Fehler an den &amp;Programmbohrungen</translation>
    </message>
    <message>
        <source>Predict the error of the frame at the program&apos;s holes.</source>
        <translation>Den Fehler des Rahmens an den Programmbohrungen vorhersagen.</translation>
    </message>
    <message>
        <source>signed in when you re-solve (audit log)</source>
        <translation>wird beim Neuberechnen angemeldet (Prüfprotokoll)</translation>
    </message>
    <message>
        <source>&amp;Re-solve</source>
        <translation>&amp;Neu berechnen</translation>
    </message>
    <message>
        <source>scale</source>
        <translation>Skalierung</translation>
    </message>
    <message>
        <source>&amp;Method:</source>
        <translation>&amp;Verfahren:</translation>
    </message>
    <message>
        <source>Hole &amp;sigma:</source>
        <translation>Bohrungs-&amp;Sigma:</translation>
    </message>
    <message>
        <source>Loss:</source>
        <translation>Verlust:</translation>
    </message>
    <message>
        <source>Check holes:</source>
        <translation>Kontrollbohrungen:</translation>
    </message>
    <message>
        <source>&amp;Engineer:</source>
        <translation>&amp;Ingenieur:</translation>
    </message>
    <message>
        <source>Checked: %1 is measured but kept out of the fit (a check hole).</source>
        <translation>Markiert: %1 wird gemessen, aber aus dem Ausgleich herausgehalten (eine Kontrollbohrung).</translation>
    </message>
    <message>
        <source>Error at the program&apos;s holes (none stored)</source>
        <translation>Fehler an den Programmbohrungen (keine gespeichert)</translation>
    </message>
    <message>
        <source>Error at the &amp;program&apos;s %1 holes</source>
        <translation>Fehler an den %1 &amp;Programmbohrungen</translation>
    </message>
    <message>
        <source>This session&apos;s result cannot be re-solved: %1</source>
        <translation>Das Ergebnis dieser Sitzung kann nicht neu berechnet werden: %1</translation>
    </message>
    <message>
        <source>Asks for an engineer&apos;s sign-in: the re-solve is recorded in the audit log with the name and role.</source>
        <translation>Erfordert die Anmeldung eines Ingenieurs: die Neuberechnung wird mit Name und Rolle im Prüfprotokoll festgehalten.</translation>
    </message>
    <message>
        <source>Re-solve (engineer)</source>
        <translation>Neu berechnen (Ingenieur)</translation>
    </message>
    <message>
        <source>Re-solve the base detection of %1 with %2; the new result is stored in the session.</source>
        <translation>Basiserkennung von %1 mit %2 neu berechnen; das neue Ergebnis wird in der Sitzung gespeichert.</translation>
    </message>
    <message>
        <source>Not re-solved: it needs an engineer&apos;s sign-in.</source>
        <translation>Nicht neu berechnet: dafür ist die Anmeldung eines Ingenieurs nötig.</translation>
    </message>
    <message>
        <source>Not re-solved: %1</source>
        <translation>Nicht neu berechnet: %1</translation>
    </message>
    <message>
        <source>Re-solving...</source>
        <translation>Wird neu berechnet...</translation>
    </message>
    <message>
        <source>Not stored: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Stored result %1 (%2, %3)</source>
        <translation>Ergebnis %1 gespeichert (%2, %3)</translation>
    </message>
    <message>
        <source>; result %1 is kept</source>
        <translation>; Ergebnis %1 bleibt erhalten</translation>
    </message>
    <message>
        <source>; older file migrated to %1</source>
        <translation>; ältere Datei migriert nach %1</translation>
    </message>
</context>
<context>
    <name>ResultHtml</name>
    <message>
        <source>X (mm)</source>
        <translation>X (mm)</translation>
    </message>
    <message>
        <source>Y (mm)</source>
        <translation>Y (mm)</translation>
    </message>
    <message>
        <source>Z (mm)</source>
        <translation>Z (mm)</translation>
    </message>
    <message>
        <source>A (deg)</source>
        <translation>A (deg)</translation>
    </message>
    <message>
        <source>B (deg)</source>
        <translation>B (deg)</translation>
    </message>
    <message>
        <source>C (deg)</source>
        <translation>C (deg)</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Compensation frame&lt;/b&gt; actual_from_nominal (p_actual = C &amp;middot; p_nominal, robot base):&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Kompensationsrahmen&lt;/b&gt; actual_from_nominal (p_actual = C &amp;middot; p_nominal, Roboterbasis):&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Fit&lt;/b&gt;: RMS %1 mm, max %2 mm over %3 hole(s)</source>
        <translation>&lt;p&gt;&lt;b&gt;Ausgleich&lt;/b&gt;: RMS %1 mm, max. %2 mm über %3 Bohrung(en)</translation>
    </message>
    <message>
        <source>; check holes RMS %1 mm, max %2 mm</source>
        <translation>; Kontrollbohrungen RMS %1 mm, max. %2 mm</translation>
    </message>
    <message>
        <source>; %1 Ceres iterations</source>
        <translation>; %1 Ceres-Iterationen</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Per-hole residuals&lt;/b&gt; (measured &amp;minus; C &amp;middot; nominal, mm)&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Residuen je Bohrung&lt;/b&gt; (gemessen &amp;minus; C &amp;middot; nominal, mm)&lt;/p&gt;</translation>
    </message>
    <message>
        <source>hole</source>
        <translation>Bohrung</translation>
    </message>
    <message>
        <source>role</source>
        <translation>Rolle</translation>
    </message>
    <message>
        <source>fit</source>
        <translation>Ausgleich</translation>
    </message>
    <message>
        <source>check</source>
        <translation>Kontrolle</translation>
    </message>
    <message>
        <source>holes</source>
        <translation>Bohrungen</translation>
    </message>
    <message>
        <source>nominal (mm)</source>
        <translation>nominal (mm)</translation>
    </message>
    <message>
        <source>measured (mm)</source>
        <translation>gemessen (mm)</translation>
    </message>
    <message>
        <source>difference (mm)</source>
        <translation>Differenz (mm)</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Inter-hole distances&lt;/b&gt;&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Bohrungsabstände&lt;/b&gt;&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Uncertainty&lt;/b&gt; of the frame (1 sigma; translation mm, rotation deg about base axes)&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Unsicherheit&lt;/b&gt; des Rahmens (1 Sigma; Verschiebung mm, Drehung deg um die Basisachsen)&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Uncertainty&lt;/b&gt;: not computed (no hole sigma given).&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Unsicherheit&lt;/b&gt;: nicht berechnet (kein Bohrungs-Sigma angegeben).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>program hole (nominal, mm)</source>
        <translation>Programmbohrung (nominal, mm)</translation>
    </message>
    <message>
        <source>sigma x</source>
        <translation>Sigma x</translation>
    </message>
    <message>
        <source>sigma y</source>
        <translation>Sigma y</translation>
    </message>
    <message>
        <source>sigma z</source>
        <translation>Sigma z</translation>
    </message>
    <message>
        <source>rms radial</source>
        <translation>RMS radial</translation>
    </message>
    <message>
        <source>95 % radius</source>
        <translation>Radius 95 %</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Predicted error at the program&apos;s holes&lt;/b&gt; (1 sigma per axis, rms radial, radius holding 95 %, mm)&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Vorhergesagter Fehler an den Programmbohrungen&lt;/b&gt; (1 Sigma je Achse, RMS radial, Radius mit 95 %, mm)&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;Residuals against the budget: chi&amp;sup2; %1 on %2 dof, variance factor %3, p = %4&lt;/p&gt;</source>
        <translation>&lt;p&gt;Residuen gegen das Budget: Chi&amp;sup2; %1 bei %2 Freiheitsgraden, Varianzfaktor %3, p = %4&lt;/p&gt;</translation>
    </message>
    <message>
        <source>budget input (at the worst program hole)</source>
        <translation>Budgetbeitrag (an der ungünstigsten Programmbohrung)</translation>
    </message>
    <message>
        <source>share</source>
        <translation>Anteil</translation>
    </message>
    <message>
        <source>u mm</source>
        <translation>u mm</translation>
    </message>
    <message>
        <source>from</source>
        <translation>aus</translation>
    </message>
    <message>
        <source> (all holes)</source>
        <translation> (alle Bohrungen)</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Uncertainty budget&lt;/b&gt;&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Unsicherheitsbudget&lt;/b&gt;&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Pixel scale&lt;/b&gt; %1 px/mm (1 sigma %2), pair RMS %3 px&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Pixelmaßstab&lt;/b&gt; %1 px/mm (1 Sigma %2), Paar-RMS %3 px&lt;/p&gt;</translation>
    </message>
    <message>
        <source>measured (px)</source>
        <translation>gemessen (px)</translation>
    </message>
    <message>
        <source>residual (px)</source>
        <translation>Residuum (px)</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Spindle position&lt;/b&gt; (visual mm) x %1, y %2 (1 sigma %3); equation 1 gives x %4, y %5; plate rotation %6 deg; RMS %7 mm&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Spindelposition&lt;/b&gt; (visuelle mm) x %1, y %2 (1 Sigma %3); Gleichung 1 ergibt x %4, y %5; Plattendrehung %6 deg; RMS %7 mm&lt;/p&gt;</translation>
    </message>
    <message>
        <source>dx (mm)</source>
        <translation>dx (mm)</translation>
    </message>
    <message>
        <source>dy (mm)</source>
        <translation>dy (mm)</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;%1&lt;/b&gt;: camera rotation theta %2 deg (1 sigma %3), scale ratio %4, RMS %5 mm, worst length error %6 mm&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;%1&lt;/b&gt;: Kameradrehung theta %2 deg (1 Sigma %3), Maßstabsverhältnis %4, RMS %5 mm, größter Längenfehler %6 mm&lt;/p&gt;</translation>
    </message>
    <message>
        <source>All moves</source>
        <translation>Alle Fahrten</translation>
    </message>
    <message>
        <source>move</source>
        <translation>Fahrt</translation>
    </message>
    <message>
        <source>residual x (mm)</source>
        <translation>Residuum x (mm)</translation>
    </message>
    <message>
        <source>residual y (mm)</source>
        <translation>Residuum y (mm)</translation>
    </message>
    <message>
        <source>length error (mm)</source>
        <translation>Längenfehler (mm)</translation>
    </message>
    <message>
        <source>Plate moves only (the paper&apos;s method)</source>
        <translation>Nur Plattenfahrten (Verfahren des Artikels)</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Beam angle&lt;/b&gt; %1 deg (1 sigma %2); slope %3, intercept %4 mm, RMS %5 mm&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Strahlwinkel&lt;/b&gt; %1 deg (1 Sigma %2); Steigung %3, Achsabschnitt %4 mm, RMS %5 mm&lt;/p&gt;</translation>
    </message>
    <message>
        <source>gauge</source>
        <translation>Endmaß</translation>
    </message>
    <message>
        <source>residual (mm)</source>
        <translation>Residuum (mm)</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Laser zero&lt;/b&gt; s_z0 = %1 mm (1 sigma of the mean %2 mm, of one reading %3 mm) from %4 readings at the safety height %5 mm&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Laser-Nullpunkt&lt;/b&gt; s_z0 = %1 mm (1 Sigma des Mittelwerts %2 mm, eines Messwerts %3 mm) aus %4 Messwerten in der Sicherheitshöhe %5 mm&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Result %1 &amp;middot; %2 &amp;middot; %3&lt;/h3&gt;</source>
        <translation>&lt;h3&gt;Ergebnis %1 &amp;middot; %2 &amp;middot; %3&lt;/h3&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;%1 by %2, drillcal %3</source>
        <translation>&lt;p&gt;%1 von %2, drillcal %3</translation>
    </message>
    <message>
        <source>; re-solves result %1 (kept)</source>
        <translation>; berechnet Ergebnis %1 neu (bleibt erhalten)</translation>
    </message>
    <message>
        <source>&lt;p&gt;The stored summary cannot be decoded: %1&lt;/p&gt;</source>
        <translation>&lt;p&gt;Die gespeicherte Zusammenfassung kann nicht gelesen werden: %1&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>ReviewData</name>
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
</context>
<context>
    <name>ReviewPage</name>
    <message>
        <source>Library (Ctrl+1)</source>
        <translation>Bibliothek (Strg+1)</translation>
    </message>
    <message>
        <source>Session (Ctrl+2)</source>
        <translation>Sitzung (Strg+2)</translation>
    </message>
    <message>
        <source>Compare (Ctrl+3)</source>
        <translation>Vergleich (Strg+3)</translation>
    </message>
    <message>
        <source>Trend (Ctrl+4)</source>
        <translation>Verlauf (Strg+4)</translation>
    </message>
    <message>
        <source>Head checks (Ctrl+5)</source>
        <translation>Kopfprüfungen (Strg+5)</translation>
    </message>
    <message>
        <source>Session cannot be opened</source>
        <translation>Sitzung kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>This session was opened from the plant database (read-only copy): a re-solve cannot be stored into it. To re-solve, open the session file on the PC that made it (%1: %2).</source>
        <translation>Diese Sitzung wurde aus der Werksdatenbank geöffnet (schreibgeschützte Kopie): eine Neuberechnung kann nicht darin gespeichert werden. Zum Neuberechnen die Sitzungsdatei auf dem PC öffnen, der sie erstellt hat (%1: %2).</translation>
    </message>
</context>
<context>
    <name>SessionDetailView</name>
    <message>
        <source>No session open.</source>
        <translation>Keine Sitzung geöffnet.</translation>
    </message>
    <message>
        <source>When (UTC)</source>
        <translation>Wann (UTC)</translation>
    </message>
    <message>
        <source>Who</source>
        <translation>Wer</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>What</source>
        <translation>Was</translation>
    </message>
    <message>
        <source>Report (PDF)...</source>
        <translation>Bericht (PDF)...</translation>
    </message>
    <message>
        <source>The session report as a PDF, from the session file alone</source>
        <translation>Der Sitzungsbericht als PDF, allein aus der Sitzungsdatei</translation>
    </message>
    <message>
        <source>Results and diagnostics</source>
        <translation>Ergebnisse und Diagnose</translation>
    </message>
    <message>
        <source>Base detection: results side by side, re-solve</source>
        <translation>Basiserkennung: Vergleich, neu berechnen</translation>
    </message>
    <message>
        <source>Audit log</source>
        <translation>Prüfprotokoll</translation>
    </message>
    <message>
        <source>S&amp;teps</source>
        <translation>Sch&amp;ritte</translation>
    </message>
    <message>
        <source>Session report (PDF)</source>
        <translation>Sitzungsbericht (PDF)</translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation>PDF-Dokumente (*.pdf)</translation>
    </message>
    <message>
        <source>The report was not written: %1</source>
        <translation>Der Bericht wurde nicht geschrieben: %1</translation>
    </message>
    <message>
        <source>Report written to %1 (%2 pages).</source>
        <translation>Bericht nach %1 geschrieben (%2 Seiten).</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; cannot be shown: %2</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; kann nicht angezeigt werden: %2</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; &amp;middot; cell &lt;b&gt;%2&lt;/b&gt; &amp;middot; workpiece &lt;b&gt;%3&lt;/b&gt; &amp;middot; operator %4 &amp;middot; created %5 &amp;middot; drillcal %6&lt;br&gt;%7 &amp;middot; %8&lt;br&gt;%9</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; &amp;middot; Zelle &lt;b&gt;%2&lt;/b&gt; &amp;middot; Werkstück &lt;b&gt;%3&lt;/b&gt; &amp;middot; Bediener %4 &amp;middot; erstellt %5 &amp;middot; drillcal %6&lt;br&gt;%7 &amp;middot; %8&lt;br&gt;%9</translation>
    </message>
    <message>
        <source>cycle time not recorded</source>
        <translation>Taktzeit nicht aufgezeichnet</translation>
    </message>
    <message>
        <source>cycle time %1 s of the recorded steps (%2)</source>
        <translation>Taktzeit %1 s der aufgezeichneten Schritte (%2)</translation>
    </message>
    <message>
        <source>not started</source>
        <translation>nicht gestartet</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <source>started</source>
        <translation>gestartet</translation>
    </message>
    <message>
        <source>%1 · %2 meas. · %3 img.</source>
        <translation>%1 · %2 Mess. · %3 Bild.</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>X (mm)</source>
        <translation>X (mm)</translation>
    </message>
    <message>
        <source>Y (mm)</source>
        <translation>Y (mm)</translation>
    </message>
    <message>
        <source>Z (mm)</source>
        <translation>Z (mm)</translation>
    </message>
    <message>
        <source>A (deg)</source>
        <translation>A (deg)</translation>
    </message>
    <message>
        <source>B (deg)</source>
        <translation>B (deg)</translation>
    </message>
    <message>
        <source>C (deg)</source>
        <translation>C (deg)</translation>
    </message>
    <message>
        <source>fit RMS (mm)</source>
        <translation>Ausgleich RMS (mm)</translation>
    </message>
    <message>
        <source>fit max (mm)</source>
        <translation>Ausgleich max. (mm)</translation>
    </message>
    <message>
        <source>check max (mm)</source>
        <translation>Kontrolle max. (mm)</translation>
    </message>
    <message>
        <source>fit holes</source>
        <translation>Ausgleichsbohrungen</translation>
    </message>
    <message>
        <source>verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>by</source>
        <translation>von</translation>
    </message>
    <message>
        <source>re-solves</source>
        <translation>berechnet neu</translation>
    </message>
    <message>
        <source>#%1 %2</source>
        <translation>#%1 %2</translation>
    </message>
    <message>
        <source>unreadable</source>
        <translation>nicht lesbar</translation>
    </message>
    <message>
        <source>move %1 %2</source>
        <translation>Fahrt %1 %2</translation>
    </message>
    <message>
        <source>after</source>
        <translation>nachher</translation>
    </message>
    <message>
        <source>before</source>
        <translation>vorher</translation>
    </message>
    <message>
        <source>%1 gauge readings and the stored fit.</source>
        <translation>%1 Endmaß-Messwerte und der gespeicherte Ausgleich.</translation>
    </message>
    <message>
        <source>This step stores no images.</source>
        <translation>Dieser Schritt speichert keine Bilder.</translation>
    </message>
    <message>
        <source>&lt;p&gt;This step has no stored result.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Dieser Schritt hat kein gespeichertes Ergebnis.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>: %1 plate holes identified, pose %2</source>
        <translation>: %1 Plattenbohrungen erkannt, Pose %2</translation>
    </message>
    <message>
        <source>: %1 holes, pose %2</source>
        <translation>: %1 Bohrungen, Pose %2</translation>
    </message>
    <message>
        <source>: centre (%1, %2) px, laser %3 mm, pose %4</source>
        <translation>: Mitte (%1, %2) px, Laser %3 mm, Pose %4</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Compensation zones&lt;/b&gt;: the newest result of every zone (each its own frame and base)&lt;/p&gt;&lt;table cellpadding=&apos;2&apos;&gt;&lt;tr&gt;&lt;th align=&apos;left&apos;&gt;Zone&lt;/th&gt;&lt;th&gt;Base&lt;/th&gt;&lt;th&gt;Method&lt;/th&gt;&lt;th&gt;Verdict&lt;/th&gt;&lt;th&gt;Result&lt;/th&gt;&lt;th&gt;Stored&lt;/th&gt;&lt;/tr&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Kompensationszonen&lt;/b&gt;: das neueste Ergebnis jeder Zone (jede mit eigenem Rahmen und eigener Basis)&lt;/p&gt;&lt;table cellpadding=&apos;2&apos;&gt;&lt;tr&gt;&lt;th align=&apos;left&apos;&gt;Zone&lt;/th&gt;&lt;th&gt;Basis&lt;/th&gt;&lt;th&gt;Verfahren&lt;/th&gt;&lt;th&gt;Bewertung&lt;/th&gt;&lt;th&gt;Ergebnis&lt;/th&gt;&lt;th&gt;Gespeichert&lt;/th&gt;&lt;/tr&gt;</translation>
    </message>
</context>
<context>
    <name>SessionTableModel</name>
    <message>
        <source>damaged</source>
        <translation>beschädigt</translation>
    </message>
    <message>
        <source>complete</source>
        <translation>vollständig</translation>
    </message>
    <message>
        <source>did not finish</source>
        <translation>nicht abgeschlossen</translation>
    </message>
    <message>
        <source>resumable</source>
        <translation>fortsetzbar</translation>
    </message>
    <message>
        <source>head check: did not finish</source>
        <translation>Kopfprüfung: nicht abgeschlossen</translation>
    </message>
    <message>
        <source>head check: within</source>
        <translation>Kopfprüfung: innerhalb</translation>
    </message>
    <message>
        <source>head check: not judged</source>
        <translation>Kopfprüfung: nicht bewertet</translation>
    </message>
    <message>
        <source>head check: drift</source>
        <translation>Kopfprüfung: Drift</translation>
    </message>
    <message>
        <source>The file</source>
        <translation>Die Datei</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Cell</source>
        <translation>Zelle</translation>
    </message>
    <message>
        <source>Workpiece</source>
        <translation>Werkstück</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Bediener</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>Remark</source>
        <translation>Bemerkung</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
</context>
<context>
    <name>TrendView</name>
    <message>
        <source>least squares (lsq)</source>
        <translation>kleinste Quadrate (lsq)</translation>
    </message>
    <message>
        <source>direct</source>
        <translation>direkt</translation>
    </message>
    <message>
        <source>two-hole</source>
        <translation>Zweilochverfahren</translation>
    </message>
    <message>
        <source>newest result of any method</source>
        <translation>neuestes Ergebnis jedes Verfahrens</translation>
    </message>
    <message>
        <source>Plot the &amp;change since the first session</source>
        <translation>Ä&amp;nderung seit der ersten Sitzung darstellen</translation>
    </message>
    <message>
        <source>Date (UTC)</source>
        <translation>Datum (UTC)</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>X (mm)</source>
        <translation>X (mm)</translation>
    </message>
    <message>
        <source>Y (mm)</source>
        <translation>Y (mm)</translation>
    </message>
    <message>
        <source>Z (mm)</source>
        <translation>Z (mm)</translation>
    </message>
    <message>
        <source>A (deg)</source>
        <translation>A (deg)</translation>
    </message>
    <message>
        <source>B (deg)</source>
        <translation>B (deg)</translation>
    </message>
    <message>
        <source>C (deg)</source>
        <translation>C (deg)</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Cell / &amp;workpiece:</source>
        <translation>Zelle / &amp;Werkstück:</translation>
    </message>
    <message>
        <source>Me&amp;thod:</source>
        <translation>Ve&amp;rfahren:</translation>
    </message>
    <message>
        <source>Compensation frame of %1 / %2 across sessions</source>
        <translation>Kompensationsrahmen von %1 / %2 über die Sitzungen</translation>
    </message>
    <message>
        <source>Compensation frame across sessions</source>
        <translation>Kompensationsrahmen über die Sitzungen</translation>
    </message>
    <message>
        <source>: change since %1</source>
        <translation>: Änderung seit %1</translation>
    </message>
    <message>
        <source>%1 session(s) of %2 / %3 in date order.</source>
        <translation>%1 Sitzung(en) von %2 / %3 nach Datum.</translation>
    </message>
    <message>
        <source>No sessions to plot.</source>
        <translation>Keine Sitzungen darzustellen.</translation>
    </message>
    <message>
        <source> %1 left out (no date or a non-finite frame).</source>
        <translation> %1 ausgelassen (kein Datum oder Rahmen nicht endlich).</translation>
    </message>
</context>
</TS>
