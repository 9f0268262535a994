<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>AppSettings</name>
    <message>
        <source>Fit RMS, green below</source>
        <translation>Ausgleichs-RMS, grün unter</translation>
    </message>
    <message>
        <source>Fit RMS, red above</source>
        <translation>Ausgleichs-RMS, rot über</translation>
    </message>
    <message>
        <source>Largest residual, green below</source>
        <translation>Größtes Residuum, grün unter</translation>
    </message>
    <message>
        <source>Largest residual, red above</source>
        <translation>Größtes Residuum, rot über</translation>
    </message>
    <message>
        <source>Hole distance error, green below</source>
        <translation>Fehler im Bohrungsabstand, grün unter</translation>
    </message>
    <message>
        <source>Hole distance error, red above</source>
        <translation>Fehler im Bohrungsabstand, rot über</translation>
    </message>
    <message>
        <source>Predicted target error, green below</source>
        <translation>Vorhergesagter Zielfehler, grün unter</translation>
    </message>
    <message>
        <source>Predicted target error, red above</source>
        <translation>Vorhergesagter Zielfehler, rot über</translation>
    </message>
    <message>
        <source>Plausible frame translation, red above</source>
        <translation>Plausible Rahmenverschiebung, rot über</translation>
    </message>
    <message>
        <source>Plausible frame rotation, red above</source>
        <translation>Plausible Rahmendrehung, rot über</translation>
    </message>
    <message>
        <source>Plant database URI: %1.</source>
        <translation>URI der Werksdatenbank: %1.</translation>
    </message>
    <message>
        <source>The cell name is empty; give the cell a name.</source>
        <translation>Der Zellenname ist leer; geben Sie der Zelle einen Namen.</translation>
    </message>
    <message>
        <source>robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>laser</source>
        <translation>Laser</translation>
    </message>
    <message>
        <source>The %1 address is empty; enter HOST:PORT or &quot;virtual&quot;.</source>
        <translation>Die Adresse für %1 ist leer; geben Sie HOST:PORT oder &quot;virtual&quot; ein.</translation>
    </message>
    <message>
        <source>Robot, camera and laser must be all &quot;virtual&quot; (the simulated cell) or all real device addresses; mixing them is not supported.</source>
        <translation>Roboter, Kamera und Laser müssen alle &quot;virtual&quot; (die simulierte Zelle) oder alle echte Geräteadressen sein; eine Mischung wird nicht unterstützt.</translation>
    </message>
    <message>
        <source>Two devices have the same address (robot %1, camera %2, laser %3): each device needs its own.</source>
        <translation>Zwei Geräte haben dieselbe Adresse (Roboter %1, Kamera %2, Laser %3): jedes Gerät braucht eine eigene.</translation>
    </message>
    <message>
        <source>The language &quot;%1&quot; is not one drillcal speaks (en, de).</source>
        <translation>Die Sprache &quot;%1&quot; wird von drillcal nicht unterstützt (en, de).</translation>
    </message>
    <message>
        <source>The live view rate must be 0 (the camera&apos;s rate) to %1 frames per second.</source>
        <translation>Die Bildrate des Livebilds muss 0 (die Rate der Kamera) bis %1 Bilder pro Sekunde betragen.</translation>
    </message>
    <message>
        <source>The tolerance &quot;%1&quot; must be a positive number of %2.</source>
        <translation>Die Toleranz &quot;%1&quot; muss eine positive Zahl in %2 sein.</translation>
    </message>
    <message>
        <source>fit RMS</source>
        <translation>Ausgleichs-RMS</translation>
    </message>
    <message>
        <source>largest residual</source>
        <translation>größtes Residuum</translation>
    </message>
    <message>
        <source>hole distance</source>
        <translation>Bohrungsabstand</translation>
    </message>
    <message>
        <source>predicted target error</source>
        <translation>vorhergesagter Zielfehler</translation>
    </message>
    <message>
        <source>The %1 green limit must be smaller than its red limit.</source>
        <translation>Für %1 muss die Grenze für grün kleiner als die Grenze für rot sein.</translation>
    </message>
    <message>
        <source> The plant library is off until it is set again.</source>
        <translation> Die Werksbibliothek ist aus, bis sie neu eingestellt wird.</translation>
    </message>
    <message>
        <source>Stored live view rate &quot;%1&quot; is not a whole number of frames per second from 0 to %2; using %3.</source>
        <translation>Die gespeicherte Bildrate des Livebilds &quot;%1&quot; ist keine ganze Zahl von 0 bis %2 Bildern pro Sekunde; verwendet wird %3.</translation>
    </message>
    <message>
        <source>Stored tolerance &quot;%1&quot; (%2) is not a positive number; using the default %3.</source>
        <translation>Die gespeicherte Toleranz &quot;%1&quot; (%2) ist keine positive Zahl; verwendet wird der Standardwert %3.</translation>
    </message>
    <message>
        <source>Stored settings are inconsistent (%1); using the defaults.</source>
        <translation>Die gespeicherten Einstellungen sind widersprüchlich (%1); verwendet werden die Standardwerte.</translation>
    </message>
    <message>
        <source>The users are in &quot;%1&quot;: that is neither the users file (file) nor the plant database (plant).</source>
        <translation>Die Benutzer sind in „%1“: das ist weder die Benutzerdatei (file) noch die Werksdatenbank (plant).</translation>
    </message>
    <message>
        <source>The users are in the plant database, but no plant database URI is set.</source>
        <translation>Die Benutzer sind in der Werksdatenbank, aber es ist keine URI der Werksdatenbank eingestellt.</translation>
    </message>
    <message>
        <source> Nobody can sign in until it is set again in the settings.</source>
        <translation> Niemand kann sich anmelden, bis das in den Einstellungen wieder eingestellt ist.</translation>
    </message>
</context>
<context>
    <name>CameraView</name>
    <message>
        <source>The camera could not be started.</source>
        <translation>Die Kamera konnte nicht gestartet werden.</translation>
    </message>
    <message>
        <source>%1 (outside the image)</source>
        <translation>%1 (außerhalb des Bildes)</translation>
    </message>
    <message>
        <source>Focus %1</source>
        <translation>Fokus %1</translation>
    </message>
    <message>
        <source>Waiting for the first camera image ...</source>
        <translation>Warten auf das erste Kamerabild ...</translation>
    </message>
    <message>
        <source>No camera image</source>
        <translation>Kein Kamerabild</translation>
    </message>
    <message>
        <source>ROI</source>
        <translation>ROI</translation>
    </message>
    <message>
        <source>%1 x %2 px</source>
        <translation>%1 x %2 px</translation>
    </message>
    <message>
        <source>frame %1</source>
        <translation>Bild %1</translation>
    </message>
    <message>
        <source>still image</source>
        <translation>Standbild</translation>
    </message>
    <message>
        <source>zoom %1%</source>
        <translation>Zoom %1%</translation>
    </message>
    <message>
        <source>pixel (%1, %2) = %3</source>
        <translation>Pixel (%1, %2) = %3</translation>
    </message>
    <message>
        <source>ROI %1,%2 %3x%4</source>
        <translation>ROI %1,%2 %3x%4</translation>
    </message>
    <message>
        <source>camera %1 fps</source>
        <translation>Kamera %1 fps</translation>
    </message>
    <message>
        <source>shown %1 fps</source>
        <translation>angezeigt %1 fps</translation>
    </message>
</context>
<context>
    <name>DeviceStatusBar</name>
    <message>
        <source>VIRTUAL CELL (simulation)</source>
        <translation>VIRTUELLE ZELLE (Simulation)</translation>
    </message>
    <message>
        <source>At least one device is simulated: nothing moves, measurements are synthetic.</source>
        <translation>Mindestens ein Gerät ist simuliert: nichts bewegt sich, die Messwerte sind synthetisch.</translation>
    </message>
    <message>
        <source> (simulated)</source>
        <translation> (simuliert)</translation>
    </message>
</context>
<context>
    <name>FrameTrendPlot</name>
    <message>
        <source>Session date</source>
        <translation>Datum der Sitzung</translation>
    </message>
    <message>
        <source>Translation (mm)</source>
        <translation>Verschiebung (mm)</translation>
    </message>
    <message>
        <source>Rotation (deg)</source>
        <translation>Drehung (deg)</translation>
    </message>
    <message>
        <source>Compensation frame across sessions</source>
        <translation>Kompensationsrahmen über die Sitzungen</translation>
    </message>
    <message>
        <source>%1 session(s) left out: missing date or non-finite frame</source>
        <translation>%1 Sitzung(en) ausgelassen: Datum fehlt oder Rahmen nicht endlich</translation>
    </message>
</context>
<context>
    <name>LaserFitPlot</name>
    <message>
        <source>Measured readings</source>
        <translation>Gemessene Werte</translation>
    </message>
    <message>
        <source>Least-squares fit</source>
        <translation>Ausgleichsgerade (kleinste Quadrate)</translation>
    </message>
    <message>
        <source>Gauge height (mm)</source>
        <translation>Höhe des Endmaßes (mm)</translation>
    </message>
    <message>
        <source>Residual</source>
        <translation>Residuum</translation>
    </message>
    <message>
        <source>No laser calibration data yet.</source>
        <translation>Noch keine Daten der Laserkalibrierung.</translation>
    </message>
    <message>
        <source>Cannot plot: %1 gauge heights but %2 readings.</source>
        <translation>Keine Darstellung möglich: %1 Endmaßhöhen, aber %2 Messwerte.</translation>
    </message>
    <message>
        <source>Cannot plot: point %1 is not a number (gauge %2, reading %3).</source>
        <translation>Keine Darstellung möglich: Punkt %1 ist keine Zahl (Endmaß %2, Messwert %3).</translation>
    </message>
    <message>
        <source>Cannot plot: the fit has %1 residuals for %2 points.</source>
        <translation>Keine Darstellung möglich: der Ausgleich hat %1 Residuen für %2 Punkte.</translation>
    </message>
    <message>
        <source>Laser calibration: %1 readings (no fit yet)</source>
        <translation>Laserkalibrierung: %1 Messwerte (noch kein Ausgleich)</translation>
    </message>
    <message>
        <source>Reading (mm)</source>
        <translation>Messwert (mm)</translation>
    </message>
    <message>
        <source>Residual: reading - fit (µm)</source>
        <translation>Residuum: Messwert - Ausgleich (µm)</translation>
    </message>
    <message>
        <source>Readings (dots) and least-squares fit (line)</source>
        <translation>Messwerte (Punkte) und Ausgleichsgerade (Linie)</translation>
    </message>
</context>
<context>
    <name>LoginDialog</name>
    <message>
        <source>Sign in</source>
        <translation>Anmelden</translation>
    </message>
    <message>
        <source>Needs the sign-in of %1; it is recorded in the session&apos;s audit log with your name and role.</source>
        <translation>Erfordert die Anmeldung von %1; sie wird mit Ihrem Namen und Ihrer Rolle im Prüfprotokoll der Sitzung festgehalten.</translation>
    </message>
    <message>
        <source>any user</source>
        <translation>einem beliebigen Benutzer</translation>
    </message>
    <message>
        <source>an engineer or an administrator</source>
        <translation>einem Ingenieur oder einem Administrator</translation>
    </message>
    <message>
        <source>an administrator</source>
        <translation>einem Administrator</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Name:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Passwort:</translation>
    </message>
    <message>
        <source>&amp;Reason:</source>
        <translation>&amp;Begründung:</translation>
    </message>
    <message>
        <source>Sign</source>
        <translation>Unterzeichnen</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>&lt; Back   Alt+B</source>
        <translation>&lt; Zurück   Alt+B</translation>
    </message>
    <message>
        <source>Next &gt;   Alt+N</source>
        <translation>Weiter &gt;   Alt+N</translation>
    </message>
    <message>
        <source>Previous step (Alt+B)</source>
        <translation>Vorheriger Schritt (Alt+B)</translation>
    </message>
    <message>
        <source>Next step (Alt+N)</source>
        <translation>Nächster Schritt (Alt+N)</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Zurück</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Weiter</translation>
    </message>
    <message>
        <source>&lt;p style=&apos;font-size:13pt&apos;&gt;%1&lt;/p&gt;&lt;p style=&apos;color:#666&apos;&gt;The guided page for this step is not part of this build yet.&lt;/p&gt;</source>
        <translation>&lt;p style=&apos;font-size:13pt&apos;&gt;%1&lt;/p&gt;&lt;p style=&apos;color:#666&apos;&gt;Die geführte Seite für diesen Schritt ist in dieser Version noch nicht enthalten.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Settings...</source>
        <translation>&amp;Einstellungen...</translation>
    </message>
    <message>
        <source>&amp;Test devices...</source>
        <translation>Geräte &amp;testen...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Go</source>
        <translation>&amp;Gehe zu</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Alt+N&lt;/b&gt;&lt;/td&gt;&lt;td&gt;next step&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Alt+B&lt;/b&gt;&lt;/td&gt;&lt;td&gt;previous step&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+0&lt;/b&gt;&lt;/td&gt;&lt;td&gt;start screen&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+1 .. Ctrl+5&lt;/b&gt;&lt;/td&gt;&lt;td&gt;steps 1 to 5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+6&lt;/b&gt;&lt;/td&gt;&lt;td&gt;review&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+M&lt;/b&gt;&lt;/td&gt;&lt;td&gt;run the current step (Capture / Measure)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Alt+M / Alt+C&lt;/b&gt;&lt;/td&gt;&lt;td&gt;motion dialog: move / cancel&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Ctrl+,&lt;/b&gt;&lt;/td&gt;&lt;td&gt;settings&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Tab / Shift+Tab&lt;/b&gt;&lt;/td&gt;&lt;td&gt;next / previous field&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td colspan=&apos;2&apos;&gt;&lt;i&gt;Camera view:&lt;/i&gt; wheel zoom, F fit, 1 actual pixels, +/- zoom, middle or Space+drag pan, drag ROI, Esc clear ROI&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Alt+N&lt;/b&gt;&lt;/td&gt;&lt;td&gt;nächster Schritt&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Alt+B&lt;/b&gt;&lt;/td&gt;&lt;td&gt;vorheriger Schritt&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Strg+0&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Startseite&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Strg+1 .. Strg+5&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Schritte 1 bis 5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Strg+6&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Auswertung&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Strg+M&lt;/b&gt;&lt;/td&gt;&lt;td&gt;aktuellen Schritt ausführen (Aufnahme / Messen)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Alt+M / Alt+C&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Bewegungsdialog: fahren / abbrechen&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Strg+,&lt;/b&gt;&lt;/td&gt;&lt;td&gt;Einstellungen&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Tab / Umschalt+Tab&lt;/b&gt;&lt;/td&gt;&lt;td&gt;nächstes / vorheriges Feld&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td colspan=&apos;2&apos;&gt;&lt;i&gt;Kameraansicht:&lt;/i&gt; Mausrad zoomen, F einpassen, 1 Originalpixel, +/- zoomen, mittlere Taste oder Leertaste+Ziehen verschieben, Ziehen ROI, Esc ROI löschen&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
    <message>
        <source>&amp;About drillcal</source>
        <translation>Ü&amp;ber drillcal</translation>
    </message>
    <message>
        <source>About drillcal</source>
        <translation>Über drillcal</translation>
    </message>
    <message>
        <source>&lt;b&gt;drillcal %1&lt;/b&gt;&lt;br&gt;Vision-based base detection for robot drilling cells.</source>
        <translation>&lt;b&gt;drillcal %1&lt;/b&gt;&lt;br&gt;Kamerabasierte Basiserkennung für Roboter-Bohrzellen.</translation>
    </message>
    <message>
        <source>drillcal - %1</source>
        <translation>drillcal - %1</translation>
    </message>
    <message>
        <source>not contacted yet (a session start contacts it)</source>
        <translation>noch nicht kontaktiert (der Start einer Sitzung kontaktiert es)</translation>
    </message>
    <message>
        <source>Tolerances not changed</source>
        <translation>Toleranzen nicht geändert</translation>
    </message>
    <message>
        <source>The change could not be recorded, so it was not applied: %1</source>
        <translation>Die Änderung konnte nicht protokolliert werden und wurde daher nicht übernommen: %1</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Type your user name.</source>
        <translation>Geben Sie Ihren Benutzernamen ein.</translation>
    </message>
    <message>
        <source>Say why: the reason is written to the audit log.</source>
        <translation>Geben Sie eine Begründung an: sie wird in das Prüfprotokoll geschrieben.</translation>
    </message>
    <message>
        <source>The camera sent an empty image.</source>
        <translation>Die Kamera hat ein leeres Bild gesendet.</translation>
    </message>
    <message>
        <source>The camera sent an image this view cannot show (OpenCV type %1; expected 8-bit grey). Check the camera&apos;s pixel format setting.</source>
        <translation>Die Kamera hat ein Bild gesendet, das diese Ansicht nicht darstellen kann (OpenCV-Typ %1; erwartet 8-Bit-Grau). Prüfen Sie die Einstellung des Pixelformats der Kamera.</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>Laser</source>
        <translation>Laser</translation>
    </message>
    <message>
        <source>not connected</source>
        <translation>nicht verbunden</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>verbinde</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>verbunden</translation>
    </message>
    <message>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Session time on %1</source>
        <translation>Uhrzeit der Sitzung am %1</translation>
    </message>
    <message>
        <source>Session date and time</source>
        <translation>Datum und Uhrzeit der Sitzung</translation>
    </message>
    <message>
        <source>Session date</source>
        <translation>Datum der Sitzung</translation>
    </message>
    <message>
        <source>Start or resume a session.</source>
        <translation>Eine Sitzung starten oder fortsetzen.</translation>
    </message>
    <message>
        <source>Find the calibration plate&apos;s holes in the camera image to get the pixel scale and the spindle position.</source>
        <translation>Die Bohrungen der Kalibrierplatte im Kamerabild finden, um den Pixelmaßstab und die Spindelposition zu bestimmen.</translation>
    </message>
    <message>
        <source>Move the robot in its tool X and Y and watch the holes move to get the camera angle.</source>
        <translation>Den Roboter in Werkzeug-X und -Y fahren und die Bewegung der Bohrungen verfolgen, um den Kamerawinkel zu bestimmen.</translation>
    </message>
    <message>
        <source>Measure the gauge blocks with the laser to get the beam angle, then zero it.</source>
        <translation>Die Endmaße mit dem Laser messen, um den Strahlwinkel zu bestimmen, dann den Laser-Nullabgleich durchführen.</translation>
    </message>
    <message>
        <source>Measure the datum holes of the workpiece to get the compensation frame.</source>
        <translation>Die Bezugsbohrungen des Werkstücks messen, um den Kompensationsrahmen zu bestimmen.</translation>
    </message>
    <message>
        <source>Write the corrected base to the robot, read it back, and save the report.</source>
        <translation>Die korrigierte Basis in den Roboter schreiben, zurücklesen und den Bericht speichern.</translation>
    </message>
    <message>
        <source>Look at saved sessions, compare them and follow the compensation frame over time.</source>
        <translation>Gespeicherte Sitzungen ansehen, vergleichen und den Verlauf des Kompensationsrahmens verfolgen.</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Auswertung</translation>
    </message>
    <message>
        <source>Plant library: no database set, %1 session(s) queued</source>
        <translation>Werksbibliothek: keine Datenbank eingestellt, %1 Sitzung(en) in der Warteschlange</translation>
    </message>
    <message>
        <source>%1 session(s) queued</source>
        <translation>%1 Sitzung(en) in der Warteschlange</translation>
    </message>
    <message>
        <source>Plant library: %1</source>
        <translation>Werksbibliothek: %1</translation>
    </message>
    <message>
        <source>The settings say the users are in the plant database, but no plant database URI is set: nobody can sign in until Settings &gt; Plant library names it.</source>
        <translation>Laut Einstellungen sind die Benutzer in der Werksdatenbank, aber es ist keine URI der Werksdatenbank eingestellt: niemand kann sich anmelden, bis Einstellungen &gt; Werksbibliothek sie nennt.</translation>
    </message>
    <message>
        <source>The settings name an unknown place for the users (&quot;%1&quot;): nobody can sign in until Settings &gt; Plant library says where they are.</source>
        <translation>Die Einstellungen nennen einen unbekannten Ort für die Benutzer („%1“): niemand kann sich anmelden, bis Einstellungen &gt; Werksbibliothek sagt, wo sie sind.</translation>
    </message>
    <message>
        <source>Checking the sign-in with %1...</source>
        <translation>Anmeldung wird geprüft (%1)...</translation>
    </message>
</context>
<context>
    <name>SceneActors</name>
    <message>
        <source>ROBOT BASE</source>
        <translation>ROBOTERBASIS</translation>
    </message>
    <message>
        <source>excluded</source>
        <translation>ausgeschlossen</translation>
    </message>
    <message>
        <source>zone %1 · base %2</source>
        <translation>Zone %1 · Basis %2</translation>
    </message>
    <message>
        <source>BASE nominal / corrected</source>
        <translation>BASIS nominal / korrigiert</translation>
    </message>
    <message>
        <source>BASE nominal</source>
        <translation>BASIS nominal</translation>
    </message>
    <message>
        <source>BASE corrected</source>
        <translation>BASIS korrigiert</translation>
    </message>
</context>
<context>
    <name>SceneView</name>
    <message>
        <source>&amp;Reset view</source>
        <translation>Ansicht &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>Look at all objects from the default direction</source>
        <translation>Alle Objekte aus der Standardrichtung ansehen</translation>
    </message>
    <message>
        <source>Residuals &amp;magnified:</source>
        <translation>Residuen &amp;vergrößert:</translation>
    </message>
    <message>
        <source>Residual vectors are drawn this many times their true length</source>
        <translation>Residuenvektoren werden um diesen Faktor länger gezeichnet als in Wirklichkeit</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:%1&apos;&gt;&amp;#9679;&lt;/span&gt;&amp;nbsp;measured&amp;nbsp;(fit) &amp;nbsp; &lt;span style=&apos;color:%2&apos;&gt;&amp;#9679;&lt;/span&gt;&amp;nbsp;measured&amp;nbsp;(check) &amp;nbsp; &lt;span style=&apos;color:%3&apos;&gt;&amp;#9675;&lt;/span&gt;&amp;nbsp;nominal &amp;nbsp; &lt;span style=&apos;color:%4&apos;&gt;&amp;#10132;&lt;/span&gt;&amp;nbsp;residuals&amp;nbsp;x%5</source>
        <translation>&lt;span style=&apos;color:%1&apos;&gt;&amp;#9679;&lt;/span&gt;&amp;nbsp;Ist&amp;nbsp;(Ausgleich) &amp;nbsp; &lt;span style=&apos;color:%2&apos;&gt;&amp;#9679;&lt;/span&gt;&amp;nbsp;Ist&amp;nbsp;(Kontrolle) &amp;nbsp; &lt;span style=&apos;color:%3&apos;&gt;&amp;#9675;&lt;/span&gt;&amp;nbsp;Soll &amp;nbsp; &lt;span style=&apos;color:%4&apos;&gt;&amp;#10132;&lt;/span&gt;&amp;nbsp;Residuen&amp;nbsp;x%5</translation>
    </message>
</context>
<context>
    <name>Screenshots</name>
    <message>
        <source>Compensation frame of %1 / %2 across sessions</source>
        <translation>Kompensationsrahmen von %1 / %2 über die Sitzungen</translation>
    </message>
</context>
<context>
    <name>SettingsDialog</name>
    <message>
        <source>Settings - cell configuration</source>
        <translation>Einstellungen - Zellenkonfiguration</translation>
    </message>
    <message>
        <source>&amp;Cell name:</source>
        <translation>&amp;Zellenname:</translation>
    </message>
    <message>
        <source>virtual, or HOST:PORT of KUKAVARPROXY (port 7000)</source>
        <translation>virtual, oder HOST:PORT von KUKAVARPROXY (Port 7000)</translation>
    </message>
    <message>
        <source>&amp;Robot:</source>
        <translation>&amp;Roboter:</translation>
    </message>
    <message>
        <source>virtual, or the camera name / HOST</source>
        <translation>virtual, oder Kameraname / HOST</translation>
    </message>
    <message>
        <source>C&amp;amera:</source>
        <translation>&amp;Kamera:</translation>
    </message>
    <message>
        <source>virtual, or HOST:PORT of the DL-EN1 (port 64000)</source>
        <translation>virtual, oder HOST:PORT des DL-EN1 (Port 64000)</translation>
    </message>
    <message>
        <source>&amp;Laser:</source>
        <translation>&amp;Laser:</translation>
    </message>
    <message>
        <source>Enter &lt;b&gt;virtual&lt;/b&gt; to use the simulated device of the virtual cell.&lt;br&gt;Robot: HOST:PORT of KUKAVARPROXY (port 7000). Laser: HOST:PORT of the Keyence DL-EN1 (port 64000). Camera: the camera&apos;s name or address.</source>
        <translation>Geben Sie &lt;b&gt;virtual&lt;/b&gt; ein, um das simulierte Gerät der virtuellen Zelle zu verwenden.&lt;br&gt;Roboter: HOST:PORT von KUKAVARPROXY (Port 7000). Laser: HOST:PORT des Keyence DL-EN1 (Port 64000). Kamera: Name oder Adresse der Kamera.</translation>
    </message>
    <message>
        <source>&amp;Devices</source>
        <translation>&amp;Geräte</translation>
    </message>
    <message>
        <source>&amp;Cell configuration file:</source>
        <translation>Zell&amp;konfigurationsdatei:</translation>
    </message>
    <message>
        <source>JSON with plate, taught poses and datum holes; needed for a real cell</source>
        <translation>JSON: Platte, Posen, Bezugsbohrungen; für reale Zelle nötig</translation>
    </message>
    <message>
        <source>Virtual cell sce&amp;nario:</source>
        <translation>Sze&amp;nario (virtuelle Zelle):</translation>
    </message>
    <message>
        <source>empty: the default virtual cell; e.g. docs/examples/long_part_scenario.json</source>
        <translation>leer: virtuelle Standardzelle; z. B. docs/examples/long_part_scenario.json</translation>
    </message>
    <message>
        <source>Virtual cell &amp;zones:</source>
        <translation>&amp;Zonen (virtuelle Zelle):</translation>
    </message>
    <message>
        <source>empty: no zones; e.g. docs/examples/long_part_zones.json (step 4 zone by zone)</source>
        <translation>leer: keine Zonen; z. B. docs/examples/long_part_zones.json (Schritt 4 je Zone)</translation>
    </message>
    <message>
        <source>&amp;Session folder:</source>
        <translation>&amp;Sitzungsordner:</translation>
    </message>
    <message>
        <source>empty: the default data folder</source>
        <translation>leer: der Standard-Datenordner</translation>
    </message>
    <message>
        <source>&amp;Files</source>
        <translation>Date&amp;ien</translation>
    </message>
    <message>
        <source>empty: no plant library; e.g. postgresql://cell3_pc@db.plant/drillcal</source>
        <translation>leer: keine Werksbibliothek; z. B. postgresql://cell3_pc@db.plant/drillcal</translation>
    </message>
    <message>
        <source>Plant &amp;database URI:</source>
        <translation>URI der Werks&amp;datenbank:</translation>
    </message>
    <message>
        <source>Publish the &amp;images too (about 12 MB per session)</source>
        <translation>Auch die &amp;Bilder veröffentlichen (etwa 12 MB pro Sitzung)</translation>
    </message>
    <message>
        <source>The one setting that points this PC at the plant&apos;s PostgreSQL server (docs/PLANT_LIBRARY.md). Closed sessions are queued and published in the background; the review can list the library beside a folder. The password belongs in ~/.pgpass, not here. Reviewers use a login of the read-only role drillcal_reviewer.</source>
        <translation>Die eine Einstellung, die diesen PC mit dem PostgreSQL-Server des Werks verbindet (docs/PLANT_LIBRARY.md). Abgeschlossene Sitzungen werden in eine Warteschlange gestellt und im Hintergrund veröffentlicht; die Auswertung kann die Bibliothek neben einem Ordner auflisten. Das Passwort gehört in ~/.pgpass, nicht hierher. Prüfer verwenden eine Anmeldung der Nur-Lese-Rolle drillcal_reviewer.</translation>
    </message>
    <message>
        <source>&amp;Plant library</source>
        <translation>&amp;Werksbibliothek</translation>
    </message>
    <message>
        <source> deg</source>
        <translation> deg</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>&amp;Tolerances</source>
        <translation>&amp;Toleranzen</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen...</translation>
    </message>
    <message>
        <source>Session folder</source>
        <translation>Sitzungsordner</translation>
    </message>
    <message>
        <source>Cell configuration file</source>
        <translation>Zellkonfigurationsdatei</translation>
    </message>
    <message>
        <source>Cell configurations (*.json);;All files (*)</source>
        <translation>Zellkonfigurationen (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <source>The screens, messages and session reports in this language. The change takes effect when drillcal is started again. Session files and exports stay the same in every language.</source>
        <translation>Bildschirme, Meldungen und Sitzungsberichte in dieser Sprache. Die Änderung wird beim nächsten Start von drillcal wirksam. Sitzungsdateien und Exporte sind in jeder Sprache gleich.</translation>
    </message>
    <message>
        <source>L&amp;anguage</source>
        <translation>S&amp;prache</translation>
    </message>
    <message>
        <source>This PC&apos;s users file</source>
        <translation>Benutzerdatei dieses PCs</translation>
    </message>
    <message>
        <source>The plant database (every cell PC&apos;s users)</source>
        <translation>Die Werksdatenbank (die Benutzer aller Zellen-PCs)</translation>
    </message>
    <message>
        <source>Where sign-in and sign-off look for users and passwords. With the plant database, nobody can sign in while its server does not answer: there is no fallback to the PC&apos;s file (docs/ROLES.md).</source>
        <translation>Wo Anmeldung und Freigabe Benutzer und Passwörter suchen. Mit der Werksdatenbank kann sich niemand anmelden, solange ihr Server nicht antwortet: es gibt keinen Rückgriff auf die Datei des PCs (docs/ROLES.md).</translation>
    </message>
    <message>
        <source>&amp;Users and passwords:</source>
        <translation>&amp;Benutzer und Passwörter:</translation>
    </message>
    <message>
        <source>Changing a tolerance is an engineer&apos;s action: OK asks for an engineer&apos;s sign-in, and the change is recorded with the engineer&apos;s name and role and every old and new value.</source>
        <translation>Eine Toleranz ändert nur ein Ingenieur: OK fragt nach der Anmeldung eines Ingenieurs, und die Änderung wird mit Name und Rolle des Ingenieurs und jedem alten und neuen Wert festgehalten.</translation>
    </message>
    <message>
        <source>%1: %2 -&gt; %3 %4</source>
        <translation>%1: %2 -&gt; %3 %4</translation>
    </message>
    <message>
        <source>Change the tolerances (engineer)</source>
        <translation>Toleranzen ändern (Ingenieur)</translation>
    </message>
    <message>
        <source>I change the tolerances of the base detection (used from the next session on):&lt;br&gt;%1</source>
        <translation>Ich ändere die Toleranzen der Basiserkennung (gültig ab der nächsten Sitzung):&lt;br&gt;%1</translation>
    </message>
    <message>
        <source>Nothing was applied or saved: changing the tolerances needs an engineer&apos;s sign-in. Press OK to sign in, or Cancel.</source>
        <translation>Nichts wurde übernommen oder gespeichert: Für das Ändern der Toleranzen ist die Anmeldung eines Ingenieurs nötig. OK zum Anmelden, oder Abbrechen.</translation>
    </message>
    <message>
        <source>Nothing was applied or saved: %1 Press OK to sign in again, or Cancel.</source>
        <translation>Nichts wurde übernommen oder gespeichert: %1 OK zum erneuten Anmelden, oder Abbrechen.</translation>
    </message>
</context>
<context>
    <name>StartPage</name>
    <message>
        <source>Start a new base detection session, resume an interrupted one, or open a saved session to review it.</source>
        <translation>Starten Sie eine neue Sitzung zur Basiserkennung, setzen Sie eine unterbrochene fort, oder öffnen Sie eine gespeicherte Sitzung zur Auswertung.</translation>
    </message>
    <message>
        <source>New session</source>
        <translation>Neue Sitzung</translation>
    </message>
    <message>
        <source>&amp;Cell:</source>
        <translation>&amp;Zelle:</translation>
    </message>
    <message>
        <source>part number or name of the workpiece</source>
        <translation>Teilenummer oder Name des Werkstücks</translation>
    </message>
    <message>
        <source>&amp;Workpiece:</source>
        <translation>&amp;Werkstück:</translation>
    </message>
    <message>
        <source>your name</source>
        <translation>Ihr Name</translation>
    </message>
    <message>
        <source>&amp;Operator:</source>
        <translation>&amp;Bediener:</translation>
    </message>
    <message>
        <source>&amp;Start new session</source>
        <translation>Neue Sitzung &amp;starten</translation>
    </message>
    <message>
        <source>Interrupted session</source>
        <translation>Unterbrochene Sitzung</translation>
    </message>
    <message>
        <source>&amp;Resume session</source>
        <translation>Sitzung &amp;fortsetzen</translation>
    </message>
    <message>
        <source>Review and shift check</source>
        <translation>Auswertung und Schichtprüfung</translation>
    </message>
    <message>
        <source>Look at a saved session: its steps, images and results, re-solve it, or compare sessions.</source>
        <translation>Eine gespeicherte Sitzung ansehen: ihre Schritte, Bilder und Ergebnisse, sie neu berechnen oder Sitzungen vergleichen.</translation>
    </message>
    <message>
        <source>Open saved session for re&amp;view...</source>
        <translation>Gespeicherte Sitzung zur &amp;Auswertung öffnen...</translation>
    </message>
    <message>
        <source>Start of a shift: check the measuring head against the cell&apos;s calibration (plate and laser zero, about a minute); a drifted head blocks base detection.</source>
        <translation>Zu Schichtbeginn: den Messkopf gegen die Kalibrierung der Zelle prüfen (Platte und Laser-Nullpunkt, etwa eine Minute); ein driftender Kopf sperrt die Basiserkennung.</translation>
    </message>
    <message>
        <source>Run &amp;head check...</source>
        <translation>&amp;Kopfprüfung starten...</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;last change %2</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;&lt;br&gt;letzte Änderung %2</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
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
        <source>Fill in: %1</source>
        <translation>Auszufüllen: %1</translation>
    </message>
</context>
<context>
    <name>TestPatternSource</name>
    <message>
        <source>test pattern %1x%2 at %3</source>
        <translation>Testbild %1x%2 mit %3</translation>
    </message>
    <message>
        <source>full speed</source>
        <translation>voller Geschwindigkeit</translation>
    </message>
    <message>
        <source>The test pattern needs a place to send its frames.</source>
        <translation>Das Testbild braucht ein Ziel für seine Bilder.</translation>
    </message>
    <message>
        <source>The test pattern is already running; stop it first.</source>
        <translation>Das Testbild läuft bereits; halten Sie es zuerst an.</translation>
    </message>
    <message>
        <source>The test pattern options are invalid (size &gt;= 16 px, rate &gt;= 0, scale &gt; 0).</source>
        <translation>Die Optionen des Testbilds sind ungültig (Größe &gt;= 16 px, Rate &gt;= 0, Maßstab &gt; 0).</translation>
    </message>
    <message>
        <source>Test pattern: %1</source>
        <translation>Testbild: %1</translation>
    </message>
</context>
<context>
    <name>VtkGlWidget</name>
    <message>
        <source>The 3D view needs OpenGL %1, but no OpenGL context can be created on this display (platform &quot;%2&quot;). Install or update the graphics driver; everything else works.</source>
        <translation>Die 3D-Ansicht braucht OpenGL %1, aber auf dieser Anzeige lässt sich kein OpenGL-Kontext erzeugen (Plattform &quot;%2&quot;). Installieren oder aktualisieren Sie den Grafiktreiber; alles andere funktioniert.</translation>
    </message>
    <message>
        <source>The 3D view needs OpenGL %1, but the graphics driver offers only OpenGL %2. Install or update the graphics driver; everything else works.</source>
        <translation>Die 3D-Ansicht braucht OpenGL %1, aber der Grafiktreiber bietet nur OpenGL %2. Installieren oder aktualisieren Sie den Grafiktreiber; alles andere funktioniert.</translation>
    </message>
    <message>
        <source>The 3D view needs OpenGL %1, but the OpenGL context cannot be used on this display (platform &quot;%2&quot;). Install or update the graphics driver; everything else works.</source>
        <translation>Die 3D-Ansicht braucht OpenGL %1, aber der OpenGL-Kontext ist auf dieser Anzeige nicht nutzbar (Plattform &quot;%2&quot;). Installieren oder aktualisieren Sie den Grafiktreiber; alles andere funktioniert.</translation>
    </message>
    <message>
        <source>The 3D view could not create its OpenGL context. Everything else works.</source>
        <translation>Die 3D-Ansicht konnte ihren OpenGL-Kontext nicht erzeugen. Alles andere funktioniert.</translation>
    </message>
    <message>
        <source>The 3D view needs OpenGL %1.%2, but the driver offers only OpenGL %3. Install or update the graphics driver; everything else works.</source>
        <translation>Die 3D-Ansicht braucht OpenGL %1.%2, aber der Treiber bietet nur OpenGL %3. Installieren oder aktualisieren Sie den Grafiktreiber; alles andere funktioniert.</translation>
    </message>
    <message>
        <source>The 3D view could not use its OpenGL context. Everything else works.</source>
        <translation>Die 3D-Ansicht konnte ihren OpenGL-Kontext nicht nutzen. Alles andere funktioniert.</translation>
    </message>
    <message>
        <source>VTK could not initialise OpenGL in this context. Everything else works.</source>
        <translation>VTK konnte OpenGL in diesem Kontext nicht initialisieren. Alles andere funktioniert.</translation>
    </message>
</context>
<context>
    <name>Wizard</name>
    <message>
        <source>%1 / %2, operator %3: %4</source>
        <translation>%1 / %2, Bediener %3: %4</translation>
    </message>
    <message>
        <source>Accept anyway (engineer)</source>
        <translation>Trotzdem annehmen (Ingenieur)</translation>
    </message>
    <message>
        <source>The result of %1 is %2, not green. Accepting it is recorded in the session&apos;s audit log with your name, role and reason.</source>
        <translation>Das Ergebnis von %1 ist %2, nicht grün. Die Annahme wird mit Ihrem Namen, Ihrer Rolle und der Begründung im Prüfprotokoll der Sitzung vermerkt.</translation>
    </message>
</context>
</TS>
