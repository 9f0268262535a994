<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>drillcal::report</name>
    <message>
        <source>No result is stored for this step.</source>
        <translation>Für diesen Schritt ist kein Ergebnis gespeichert.</translation>
    </message>
    <message>
        <source>plate image (measurement %s) with the detected hole centres</source>
        <translation>Plattenbild (Messung %s) mit den erkannten Bohrungsmitten</translation>
    </message>
    <message>
        <source>pixel scale</source>
        <translation>Pixelmaßstab</translation>
    </message>
    <message>
        <source>scale fit rms</source>
        <translation>RMS der Maßstabsanpassung</translation>
    </message>
    <message>
        <source>spindle offset x (image fit)</source>
        <translation>Spindelversatz x (Bildanpassung)</translation>
    </message>
    <message>
        <source>spindle offset y (image fit)</source>
        <translation>Spindelversatz y (Bildanpassung)</translation>
    </message>
    <message>
        <source>plate rotation in the image</source>
        <translation>Drehung der Platte im Bild</translation>
    </message>
    <message>
        <source>hole position fit rms</source>
        <translation>RMS der Bohrungslage-Anpassung</translation>
    </message>
    <message>
        <source>Plate holes: detected centre, its uncertainty and the residuals (image px, plate mm)</source>
        <translation>Plattenbohrungen: erkannte Mitte, ihre Unsicherheit und die Residuen (Bild px, Platte mm)</translation>
    </message>
    <message>
        <source>hole</source>
        <translation>Bohrung</translation>
    </message>
    <message>
        <source>centre x px</source>
        <translation>Mitte x px</translation>
    </message>
    <message>
        <source>centre y px</source>
        <translation>Mitte y px</translation>
    </message>
    <message>
        <source>1σ px</source>
        <translation>1σ px</translation>
    </message>
    <message>
        <source>residual x px</source>
        <translation>Residuum x px</translation>
    </message>
    <message>
        <source>residual y px</source>
        <translation>Residuum y px</translation>
    </message>
    <message>
        <source>position residual x mm</source>
        <translation>Lageresiduum x mm</translation>
    </message>
    <message>
        <source>position residual y mm</source>
        <translation>Lageresiduum y mm</translation>
    </message>
    <message>
        <source>direction image (measurement %s), move %s</source>
        <translation>Richtungsbild (Messung %s), Bewegung %s</translation>
    </message>
    <message>
        <source>camera rotation</source>
        <translation>Kameradrehung</translation>
    </message>
    <message>
        <source>largest move length error</source>
        <translation>größter Längenfehler einer Bewegung</translation>
    </message>
    <message>
        <source>Hole displacements of the moves: residuals (mm)</source>
        <translation>Bohrungsverschiebungen der Bewegungen: Residuen (mm)</translation>
    </message>
    <message>
        <source>move</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>measured x mm</source>
        <translation>gemessen x mm</translation>
    </message>
    <message>
        <source>measured y mm</source>
        <translation>gemessen y mm</translation>
    </message>
    <message>
        <source>residual x mm</source>
        <translation>Residuum x mm</translation>
    </message>
    <message>
        <source>residual y mm</source>
        <translation>Residuum y mm</translation>
    </message>
    <message>
        <source>length error mm</source>
        <translation>Längenfehler mm</translation>
    </message>
    <message>
        <source>laser beam angle</source>
        <translation>Laserstrahlwinkel</translation>
    </message>
    <message>
        <source>slope of reading over gauge height</source>
        <translation>Steigung des Messwerts über der Endmaßhöhe</translation>
    </message>
    <message>
        <source>reading sign</source>
        <translation>Vorzeichen des Messwerts</translation>
    </message>
    <message>
        <source>fit residual rms</source>
        <translation>RMS der Anpassungsresiduen</translation>
    </message>
    <message>
        <source>Gauge readings and the fit&apos;s residuals</source>
        <translation>Endmaß-Messwerte und die Residuen der Anpassung</translation>
    </message>
    <message>
        <source>gauge height mm</source>
        <translation>Endmaßhöhe mm</translation>
    </message>
    <message>
        <source>reading mm</source>
        <translation>Messwert mm</translation>
    </message>
    <message>
        <source>residual mm</source>
        <translation>Residuum mm</translation>
    </message>
    <message>
        <source>Laser fit: reading over gauge height</source>
        <translation>Laseranpassung: Messwert über Endmaßhöhe</translation>
    </message>
    <message>
        <source>gauge height (mm)</source>
        <translation>Endmaßhöhe (mm)</translation>
    </message>
    <message>
        <source>laser reading (mm)</source>
        <translation>Lasermesswert (mm)</translation>
    </message>
    <message>
        <source>Laser fit residuals</source>
        <translation>Residuen der Laseranpassung</translation>
    </message>
    <message>
        <source>residual (µm)</source>
        <translation>Residuum (µm)</translation>
    </message>
    <message>
        <source>laser zero s_z0 (mean)</source>
        <translation>Laser-Nullpunkt s_z0 (Mittel)</translation>
    </message>
    <message>
        <source>scatter of one reading</source>
        <translation>Streuung eines Messwerts</translation>
    </message>
    <message>
        <source>safety height</source>
        <translation>Sicherheitshöhe</translation>
    </message>
    <message>
        <source>Laser zero readings</source>
        <translation>Messwerte des Laser-Nullabgleichs</translation>
    </message>
    <message>
        <source>reading</source>
        <translation>Messwert</translation>
    </message>
    <message>
        <source>Base detection: result %s (%s)</source>
        <translation>Basiserkennung: Ergebnis %s (%s)</translation>
    </message>
    <message>
        <source>, zone %s (base %d)</source>
        <translation>, Zone %s (Basis %d)</translation>
    </message>
    <message>
        <source>re-solve of result %s</source>
        <translation>Neuberechnung von Ergebnis %s</translation>
    </message>
    <message>
        <source>Compensation frame actual_from_nominal (p_actual = C · p_nominal, robot base)</source>
        <translation>Kompensationsrahmen actual_from_nominal (p_ist = C · p_nominal, Roboterbasis)</translation>
    </message>
    <message>
        <source>X mm</source>
        <translation>X mm</translation>
    </message>
    <message>
        <source>Y mm</source>
        <translation>Y mm</translation>
    </message>
    <message>
        <source>Z mm</source>
        <translation>Z mm</translation>
    </message>
    <message>
        <source>A deg</source>
        <translation>A deg</translation>
    </message>
    <message>
        <source>B deg</source>
        <translation>B deg</translation>
    </message>
    <message>
        <source>C deg</source>
        <translation>C deg</translation>
    </message>
    <message>
        <source>value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>This result has no covariance: the frame&apos;s uncertainty is not known.</source>
        <translation>Dieses Ergebnis hat keine Kovarianz: Die Unsicherheit des Rahmens ist nicht bekannt.</translation>
    </message>
    <message>
        <source>fit holes</source>
        <translation>Bohrungen in der Anpassung</translation>
    </message>
    <message>
        <source>largest fit residual</source>
        <translation>größtes Anpassungsresiduum</translation>
    </message>
    <message>
        <source>check residual rms</source>
        <translation>RMS der Kontrollresiduen</translation>
    </message>
    <message>
        <source>largest check residual</source>
        <translation>größtes Kontrollresiduum</translation>
    </message>
    <message>
        <source>largest displacement of the part (%s)</source>
        <translation>größte Verschiebung des Bauteils (%s)</translation>
    </message>
    <message>
        <source>residual test: chi-square on %d dof</source>
        <translation>Residuentest: Chi-Quadrat mit %d Freiheitsgraden</translation>
    </message>
    <message>
        <source>variance factor</source>
        <translation>Varianzfaktor</translation>
    </message>
    <message>
        <source>p-value</source>
        <translation>p-Wert</translation>
    </message>
    <message>
        <source>Datum holes: nominal, measured and residual (robot base, mm); 1σ of the measured hole</source>
        <translation>Bezugsbohrungen: nominal, gemessen und Residuum (Roboterbasis, mm); 1σ der gemessenen Bohrung</translation>
    </message>
    <message>
        <source>kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>nominal X Y Z</source>
        <translation>nominal X Y Z</translation>
    </message>
    <message>
        <source>measured X Y Z</source>
        <translation>gemessen X Y Z</translation>
    </message>
    <message>
        <source>residual dX dY dZ</source>
        <translation>Residuum dX dY dZ</translation>
    </message>
    <message>
        <source>|r| mm</source>
        <translation>|r| mm</translation>
    </message>
    <message>
        <source>Program holes: predicted error after compensation</source>
        <translation>Programmbohrungen: vorhergesagter Fehler nach der Kompensation</translation>
    </message>
    <message>
        <source>nominal X Y Z mm</source>
        <translation>nominal X Y Z mm</translation>
    </message>
    <message>
        <source>1σ X Y Z mm</source>
        <translation>1σ X Y Z mm</translation>
    </message>
    <message>
        <source>rms radial mm</source>
        <translation>RMS radial mm</translation>
    </message>
    <message>
        <source>95 % radius mm</source>
        <translation>95-%-Radius mm</translation>
    </message>
    <message>
        <source>the worst program hole</source>
        <translation>der ungünstigsten Programmbohrung</translation>
    </message>
    <message>
        <source>program hole %d</source>
        <translation>Programmbohrung %d</translation>
    </message>
    <message>
        <source>Uncertainty budget at %s (share of the variance)</source>
        <translation>Unsicherheitsbudget an %s (Anteil an der Varianz)</translation>
    </message>
    <message>
        <source>input</source>
        <translation>Eingangsgröße</translation>
    </message>
    <message>
        <source>source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>common</source>
        <translation>gemeinsam</translation>
    </message>
    <message>
        <source>u mm</source>
        <translation>u mm</translation>
    </message>
    <message>
        <source>share %</source>
        <translation>Anteil %</translation>
    </message>
    <message>
        <source>all holes</source>
        <translation>alle Bohrungen</translation>
    </message>
    <message>
        <source>per hole</source>
        <translation>je Bohrung</translation>
    </message>
    <message>
        <source>Hole distances (independent of the fit)</source>
        <translation>Bohrungsabstände (unabhängig von der Anpassung)</translation>
    </message>
    <message>
        <source>nominal mm</source>
        <translation>nominal mm</translation>
    </message>
    <message>
        <source>measured mm</source>
        <translation>gemessen mm</translation>
    </message>
    <message>
        <source>difference mm</source>
        <translation>Differenz mm</translation>
    </message>
    <message>
        <source>warning: %s</source>
        <translation>Warnung: %s</translation>
    </message>
    <message>
        <source>datum hole %s (measurement %s)</source>
        <translation>Bezugsbohrung %s (Messung %s)</translation>
    </message>
    <message>
        <source>: centre %s, %s px</source>
        <translation>: Mitte %s, %s px</translation>
    </message>
    <message>
        <source>, laser %s mm</source>
        <translation>, Laser %s mm</translation>
    </message>
    <message>
        <source> (re-measured: %s)</source>
        <translation> (nachgemessen: %s)</translation>
    </message>
    <message>
        <source>Frame exported and its read-back</source>
        <translation>Exportierter Rahmen und sein Rücklesen</translation>
    </message>
    <message>
        <source>Exports saved to a file</source>
        <translation>In eine Datei gespeicherte Exporte</translation>
    </message>
    <message>
        <source>time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>who</source>
        <translation>wer</translation>
    </message>
    <message>
        <source>format</source>
        <translation>Format</translation>
    </message>
    <message>
        <source>file</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>; read back %.6f mm, %.6f deg from the value written</source>
        <translation>; zurückgelesen %.6f mm, %.6f deg vom geschriebenen Wert entfernt</translation>
    </message>
    <message>
        <source>; not written: %s</source>
        <translation>; nicht geschrieben: %s</translation>
    </message>
    <message>
        <source>read back</source>
        <translation>zurückgelesen</translation>
    </message>
    <message>
        <source>held before</source>
        <translation>vorher gespeichert</translation>
    </message>
    <message>
        <source>nominal base</source>
        <translation>Nominalbasis</translation>
    </message>
    <message>
        <source>correction C</source>
        <translation>Korrektur C</translation>
    </message>
    <message>
        <source>No frame was exported or written to a robot in this session.</source>
        <translation>In dieser Sitzung wurde kein Rahmen exportiert oder in einen Roboter geschrieben.</translation>
    </message>
    <message>
        <source>this session (%s)</source>
        <translation>diese Sitzung (%s)</translation>
    </message>
    <message>
        <source>spindle offset x</source>
        <translation>Spindelversatz x</translation>
    </message>
    <message>
        <source>spindle offset y</source>
        <translation>Spindelversatz y</translation>
    </message>
    <message>
        <source>laser zero s_z0</source>
        <translation>Laser-Nullpunkt s_z0</translation>
    </message>
    <message>
        <source>laser reading (one reading)</source>
        <translation>Lasermesswert (ein Messwert)</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>Schritte</translation>
    </message>
    <message>
        <source>step</source>
        <translation>Schritt</translation>
    </message>
    <message>
        <source>status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <source>measurements</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <source>%d base-detection result(s) stored, each below.</source>
        <translation>%d Ergebnis(se) der Basiserkennung gespeichert, jedes unten.</translation>
    </message>
    <message>
        <source>newest: %s</source>
        <translation>neuestes: %s</translation>
    </message>
    <message>
        <source>Audit log</source>
        <translation>Prüfprotokoll</translation>
    </message>
    <message>
        <source>time (UTC)</source>
        <translation>Zeit (UTC)</translation>
    </message>
    <message>
        <source>what</source>
        <translation>was</translation>
    </message>
    <message>
        <source>OVERRIDE: %s</source>
        <translation>ÜBERSTEUERUNG: %s</translation>
    </message>
    <message>
        <source> (reason: %s)</source>
        <translation> (Grund: %s)</translation>
    </message>
    <message>
        <source>%zu direction images are stored; the first two are shown.</source>
        <translation>%zu Richtungsbilder sind gespeichert; die ersten zwei werden gezeigt.</translation>
    </message>
    <message>
        <source>Step %d: %s</source>
        <translation>Schritt %d: %s</translation>
    </message>
    <message>
        <source>intercept</source>
        <translation>Achsenabschnitt</translation>
    </message>
    <message>
        <source>gauge</source>
        <translation>Endmaß</translation>
    </message>
</context>
<context>
    <name>std</name>
    <message>
        <source>not started</source>
        <translation>nicht begonnen</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <source>started</source>
        <translation>begonnen</translation>
    </message>
    <message>
        <source>result %s (%s), %s</source>
        <translation>Ergebnis %s (%s), %s</translation>
    </message>
    <message>
        <source>result %s (%s), %s, by %s</source>
        <translation>Ergebnis %s (%s), %s, von %s</translation>
    </message>
</context>
</TS>
