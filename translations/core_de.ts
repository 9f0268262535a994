<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>CalibrationSession</name>
    <message>
        <source>%d datum hole(s) measured before the interruption are not kept: they were measured with another head calibration than the session&apos;s steps 1-3 give now</source>
        <translation>%d vor der Unterbrechung gemessene Bezugsbohrung(en) werden nicht übernommen: sie wurden mit einer anderen Kopfkalibrierung gemessen, als die Schritte 1-3 der Sitzung jetzt ergeben</translation>
    </message>
    <message>
        <source>Datum holes %s were measured before the interruption and are kept; measuring continues with the frames (every hole is measured).</source>
        <translation>Bezugsbohrungen %s wurden vor der Unterbrechung gemessen und werden übernommen; die Messung geht weiter mit den Koordinatensystemen (jede Bohrung ist gemessen).</translation>
    </message>
    <message>
        <source>Datum hole %s was measured before the interruption and is kept; measuring continues with the frames (every hole is measured).</source>
        <translation>Bezugsbohrung %s wurde vor der Unterbrechung gemessen und wird übernommen; die Messung geht weiter mit den Koordinatensystemen (jede Bohrung ist gemessen).</translation>
    </message>
    <message>
        <source>Datum holes %s were measured before the interruption and are kept; measuring continues with %s.</source>
        <translation>Bezugsbohrungen %s wurden vor der Unterbrechung gemessen und werden übernommen; die Messung geht weiter mit %s.</translation>
    </message>
    <message>
        <source>Datum hole %s was measured before the interruption and is kept; measuring continues with %s.</source>
        <translation>Bezugsbohrung %s wurde vor der Unterbrechung gemessen und wird übernommen; die Messung geht weiter mit %s.</translation>
    </message>
    <message>
        <source>, session %s</source>
        <translation>, Sitzung %s</translation>
    </message>
</context>
<context>
    <name>CellConfig</name>
    <message>
        <source>cell configuration: </source>
        <translation>Zellkonfiguration: </translation>
    </message>
</context>
<context>
    <name>CellConfigFileProblem</name>
    <message>
        <source> (line unknown)</source>
        <translation> (Zeile unbekannt)</translation>
    </message>
</context>
<context>
    <name>DeviceCellIo</name>
    <message>
        <source>the operator did not confirm the motion</source>
        <translation>der Bediener hat die Bewegung nicht bestätigt</translation>
    </message>
</context>
<context>
    <name>ExportCandidate</name>
    <message>
        <source>run %d, %s (%s)</source>
        <translation>Lauf %d, %s (%s)</translation>
    </message>
    <message>
        <source>, zone &apos;%s&apos;</source>
        <translation>, Zone &apos;%s&apos;</translation>
    </message>
    <message>
        <source>, stored %s, result %lld, verdict %s</source>
        <translation>, gespeichert %s, Ergebnis %lld, Bewertung %s</translation>
    </message>
</context>
<context>
    <name>InSightImageDecoder</name>
    <message>
        <source>the image size line is missing</source>
        <translation>die Zeile mit der Bildgröße fehlt</translation>
    </message>
    <message>
        <source>the image size line is not a number</source>
        <translation>die Zeile mit der Bildgröße ist keine Zahl</translation>
    </message>
    <message>
        <source>the image is truncated: a line of %llu hex characters (the first had %llu) ends the data after %llu of %s bytes (the BMP header&apos;s size)</source>
        <translation>das Bild ist abgeschnitten: eine Zeile mit %llu Hex-Zeichen (die erste hatte %llu) beendet die Daten nach %llu von %s Bytes (Größe laut BMP-Kopf)</translation>
    </message>
    <message>
        <source>the image data contains a non-hex character</source>
        <translation>die Bilddaten enthalten ein Zeichen, das keine Hex-Ziffer ist</translation>
    </message>
    <message>
        <source>the image data is not a BMP (it does not start with &apos;BM&apos;)</source>
        <translation>die Bilddaten sind kein BMP (sie beginnen nicht mit &apos;BM&apos;)</translation>
    </message>
    <message>
        <source>the BMP header gives an implausible size of %llu bytes</source>
        <translation>der BMP-Kopf nennt eine unplausible Größe von %llu Bytes</translation>
    </message>
    <message>
        <source>the image size line says %llu, which is neither the BMP header&apos;s %llu bytes nor its %llu hex characters (truncated or corrupt image)</source>
        <translation>die Zeile mit der Bildgröße nennt %llu, weder die %llu Bytes des BMP-Kopfs noch seine %llu Hex-Zeichen (Bild abgeschnitten oder beschädigt)</translation>
    </message>
    <message>
        <source>the checksum line is malformed</source>
        <translation>die Prüfsummenzeile ist fehlerhaft</translation>
    </message>
    <message>
        <source>the checksum line is not 4 hex digits</source>
        <translation>die Prüfsummenzeile besteht nicht aus 4 Hex-Ziffern</translation>
    </message>
    <message>
        <source>the image checksum does not match (camera %04X, computed %04X)</source>
        <translation>die Prüfsumme des Bildes stimmt nicht (Kamera %04X, berechnet %04X)</translation>
    </message>
</context>
<context>
    <name>KrlStruct</name>
    <message>
        <source>the structure value has no component %s</source>
        <translation>der Strukturwert hat keine Komponente %s</translation>
    </message>
    <message>
        <source>the %s value has no component %s</source>
        <translation>der %s-Wert hat keine Komponente %s</translation>
    </message>
    <message>
        <source>component %s of the structure value is not a number (&apos;%s&apos;)</source>
        <translation>die Komponente %s des Strukturwerts ist keine Zahl (&apos;%s&apos;)</translation>
    </message>
    <message>
        <source>component %s of the %s value is not a number (&apos;%s&apos;)</source>
        <translation>die Komponente %s des %s-Werts ist keine Zahl (&apos;%s&apos;)</translation>
    </message>
</context>
<context>
    <name>KukaRobot</name>
    <message>
        <source>: the motion helper has not finished request %d (DRILLCAL_DONE = %d); check that DRILLCAL_MOVE is running in the robot&apos;s program window and the robot is not stopped.</source>
        <translation>: das Bewegungs-Hilfsprogramm hat Auftrag %d nicht abgeschlossen (DRILLCAL_DONE = %d); prüfen Sie, ob DRILLCAL_MOVE im Programmfenster des Roboters läuft und der Roboter nicht gestoppt ist.</translation>
    </message>
    <message>
        <source>: the helper program DRILLCAL_MOVE did not take motion request %d within %d s: it is not running or it is stopped (T1: hold the enabling switch and press Start; look at the program window and $PRO_STATE1)</source>
        <translation>: das Hilfsprogramm DRILLCAL_MOVE hat Bewegungsauftrag %d nicht innerhalb von %d s übernommen: es läuft nicht oder ist gestoppt (T1: Zustimmtaster halten und Start drücken; Programmfenster und $PRO_STATE1 prüfen)</translation>
    </message>
    <message>
        <source> (the last read of DRILLCAL_ACK got no reply either: </source>
        <translation> (auch das letzte Lesen von DRILLCAL_ACK blieb ohne Antwort: </translation>
    </message>
    <message>
        <source>: the robot did not report the end of motion request %d within %d s; look at the controller&apos;s message window (error stop, software limit switch, unreachable target) and check that DRILLCAL_MOVE is running</source>
        <translation>: der Roboter hat das Ende von Bewegungsauftrag %d nicht innerhalb von %d s gemeldet; prüfen Sie das Meldungsfenster der Steuerung (Fehlerstopp, Software-Endschalter, unerreichbares Ziel) und ob DRILLCAL_MOVE läuft</translation>
    </message>
    <message>
        <source>the robot program stopped during the motion ($PRO_STATE1 %s)</source>
        <translation>das Roboterprogramm stoppte während der Bewegung ($PRO_STATE1 %s)</translation>
    </message>
    <message>
        <source>the operating mode changed from %s to %s during the motion</source>
        <translation>die Betriebsart wechselte während der Bewegung von %s zu %s</translation>
    </message>
    <message>
        <source>a stop message became active during the motion ($STOPMESS)</source>
        <translation>während der Bewegung wurde eine Stoppmeldung aktiv ($STOPMESS)</translation>
    </message>
    <message>
        <source>, motion request %d: </source>
        <translation>, Bewegungsauftrag %d: </translation>
    </message>
    <message>
        <source>the step stops here, check where the robot is</source>
        <translation>der Schritt endet hier, prüfen Sie, wo der Roboter steht</translation>
    </message>
    <message>
        <source>: the robot reported the motion as finished but stands %.2f mm from the target; check the tool and base selected in DRILLCAL_MOVE.</source>
        <translation>: der Roboter meldete die Bewegung als beendet, steht aber %.2f mm vom Ziel entfernt; prüfen Sie Werkzeug und Basis, die in DRILLCAL_MOVE gewählt sind.</translation>
    </message>
</context>
<context>
    <name>KukaVarProxyClient</name>
    <message>
        <source>&apos;%s&apos; is not a KRL variable name (e.g. $POS_ACT, BASE_DATA[3])</source>
        <translation>&apos;%s&apos; ist kein KRL-Variablenname (z. B. $POS_ACT, BASE_DATA[3])</translation>
    </message>
    <message>
        <source>an empty value cannot be written to %s</source>
        <translation>ein leerer Wert kann nicht in %s geschrieben werden</translation>
    </message>
    <message>
        <source>the controller refused the write (status 0): the variable does not exist, is write-protected (e.g. $POS_ACT, $MODE_OP, $BASE outside a program) or the value does not fit its type or range (e.g. $OV_PRO 0..100); check the name and the value</source>
        <translation>die Steuerung hat das Schreiben abgelehnt (Status 0): die Variable existiert nicht, ist schreibgeschützt (z. B. $POS_ACT, $MODE_OP, $BASE außerhalb eines Programms) oder der Wert passt nicht zu Typ oder Bereich (z. B. $OV_PRO 0..100); prüfen Sie Name und Wert</translation>
    </message>
    <message>
        <source>the controller reported a failed read (status 0); check the variable name</source>
        <translation>die Steuerung meldete ein fehlgeschlagenes Lesen (Status 0); prüfen Sie den Variablennamen</translation>
    </message>
    <message>
        <source>the controller returned an empty value: the variable does not exist, is not declared GLOBAL or its name is misspelt; check the name in the robot program&apos;s .dat file</source>
        <translation>die Steuerung lieferte einen leeren Wert: die Variable existiert nicht, ist nicht GLOBAL deklariert oder falsch geschrieben; prüfen Sie den Namen in der .dat-Datei des Roboterprogramms</translation>
    </message>
</context>
<context>
    <name>LaserReading</name>
    <message>
        <source>the surface is beyond the far end of the measuring range; move the sensor closer</source>
        <translation>die Oberfläche liegt jenseits des Messbereichsendes; fahren Sie den Sensor näher heran</translation>
    </message>
    <message>
        <source>the surface is nearer than the measuring range; move the sensor away</source>
        <translation>die Oberfläche liegt näher als der Messbereich; fahren Sie den Sensor weiter weg</translation>
    </message>
</context>
<context>
    <name>OpenSession</name>
    <message>
        <source>The session is already finished.</source>
        <translation>Die Sitzung ist bereits abgeschlossen.</translation>
    </message>
    <message>
        <source>The session to finish (%s) is not the open session (%s): nothing was finished.</source>
        <translation>Die abzuschließende Sitzung (%s) ist nicht die geöffnete Sitzung (%s): nichts wurde abgeschlossen.</translation>
    </message>
    <message>
        <source>The session cannot be finished before its frame is saved to a file or written to the robot (step 5).</source>
        <translation>Die Sitzung kann erst abgeschlossen werden, wenn ihr Rahmen in eine Datei gespeichert oder in den Roboter geschrieben ist (Schritt 5).</translation>
    </message>
    <message>
        <source>The session cannot be finished: its planned step %s is not completed.</source>
        <translation>Die Sitzung kann nicht abgeschlossen werden: ihr geplanter Schritt %s ist nicht abgeschlossen.</translation>
    </message>
</context>
<context>
    <name>PlantUsers</name>
    <message>
        <source>plant user database at %s</source>
        <translation>Werks-Benutzerdatenbank unter %s</translation>
    </message>
    <message>
        <source>plant user database at %s unreachable: </source>
        <translation>Werks-Benutzerdatenbank unter %s nicht erreichbar: </translation>
    </message>
    <message>
        <source>; nobody can sign in until it answers.</source>
        <translation>; niemand kann sich anmelden, bis sie antwortet.</translation>
    </message>
    <message>
        <source>plant user database: </source>
        <translation>Werks-Benutzerdatenbank: </translation>
    </message>
    <message>
        <source>The plant database at %s has no users table yet (schema version %d): nobody can sign in until its owner runs &apos;drillcal-cli library migrate&apos;.</source>
        <translation>Die Werksdatenbank unter %s hat noch keine Benutzertabelle (Schemaversion %d): niemand kann sich anmelden, bis ihr Verantwortlicher &apos;drillcal-cli library migrate&apos; ausführt.</translation>
    </message>
    <message>
        <source>The plant database at %s has schema version %d, newer than this drillcal&apos;s %d: update drillcal.</source>
        <translation>Die Werksdatenbank unter %s hat die Schemaversion %d, neuer als die %d dieses drillcal: aktualisieren Sie drillcal.</translation>
    </message>
    <message>
        <source>No user is set up in the plant user database at %s: nobody can sign in. An administrator adds the first user with &apos;drillcal-cli users add --role administrator NAME --db URI&apos;.</source>
        <translation>In der Werks-Benutzerdatenbank unter %s ist kein Benutzer eingerichtet: niemand kann sich anmelden. Ein Administrator legt den ersten Benutzer mit &apos;drillcal-cli users add --role administrator NAME --db URI&apos; an.</translation>
    </message>
    <message>
        <source>There is no user &apos;%s&apos; in the plant user database.</source>
        <translation>Es gibt keinen Benutzer &apos;%s&apos; in der Werks-Benutzerdatenbank.</translation>
    </message>
    <message>
        <source>The plant user database holds a damaged row for &apos;%s&apos; (role or password hash): an administrator sets its password again.</source>
        <translation>Die Werks-Benutzerdatenbank enthält einen beschädigten Eintrag für &apos;%s&apos; (Rolle oder Passwort-Hash): ein Administrator setzt sein Passwort neu.</translation>
    </message>
    <message>
        <source>Refused: the wrong password could not be recorded. </source>
        <translation>Abgelehnt: das falsche Passwort konnte nicht aufgezeichnet werden. </translation>
    </message>
    <message>
        <source>Refused: the sign-in could not be recorded. </source>
        <translation>Abgelehnt: die Anmeldung konnte nicht aufgezeichnet werden. </translation>
    </message>
    <message>
        <source>The plant user database at %s has users already: only an administrator adds users (--admin NAME).</source>
        <translation>Die Werks-Benutzerdatenbank unter %s hat bereits Benutzer: nur ein Administrator legt Benutzer an (--admin NAME).</translation>
    </message>
    <message>
        <source>There is a user &apos;%s&apos; already.</source>
        <translation>Es gibt bereits einen Benutzer &apos;%s&apos;.</translation>
    </message>
    <message>
        <source>There is no user &apos;%s&apos;.</source>
        <translation>Es gibt keinen Benutzer &apos;%s&apos;.</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is the last administrator: add another one first.</source>
        <translation>&apos;%s&apos; ist der letzte Administrator: legen Sie zuerst einen weiteren an.</translation>
    </message>
</context>
<context>
    <name>PlausibilityLimits</name>
    <message>
        <source>plausibility limits must be positive numbers (mm, deg)</source>
        <translation>die Plausibilitätsgrenzen müssen positive Zahlen sein (mm, deg)</translation>
    </message>
    <message>
        <source>the plausibility gate&apos;s point &apos;%s&apos; is not finite</source>
        <translation>der Punkt &apos;%s&apos; der Plausibilitätsprüfung ist nicht endlich</translation>
    </message>
</context>
<context>
    <name>SessionReader</name>
    <message>
        <source>&apos;%s&apos; cannot be read: </source>
        <translation>&apos;%s&apos; kann nicht gelesen werden: </translation>
    </message>
    <message>
        <source>&apos;%s&apos; has no %s result</source>
        <translation>&apos;%s&apos; hat kein Ergebnis für %s</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is damaged or not a complete session: </source>
        <translation>&apos;%s&apos; ist beschädigt oder keine vollständige Sitzung: </translation>
    </message>
</context>
<context>
    <name>SessionRunner</name>
    <message>
        <source>in the uncertainty budget s_z0 is uncertain by %.4f mm (the readings&apos; mean with the robot&apos;s position error along the approach axis and its turn at the zero pose)</source>
        <translation>im Unsicherheitsbudget ist s_z0 um %.4f mm unsicher (Mittel der Messwerte mit dem Positionsfehler des Roboters entlang der Anfahrachse und seiner Drehung in der Nullpose)</translation>
    </message>
    <message>
        <source>Captures per datum hole must be 1..%d, not %d.</source>
        <translation>Aufnahmen je Bezugsbohrung müssen 1..%d sein, nicht %d.</translation>
    </message>
    <message>
        <source>captures per datum hole: %d, chosen on the plan panel (the cell file says %d)</source>
        <translation>Aufnahmen je Bezugsbohrung: %d, im Planfeld gewählt (die Zellendatei sagt %d)</translation>
    </message>
    <message>
        <source>This cell&apos;s configuration splits the part into %zu compensation zones: step 4 measures them zone by zone (each with its own frame).</source>
        <translation>Die Konfiguration dieser Zelle teilt das Werkstück in %zu Kompensationszonen: Schritt 4 misst sie Zone für Zone (jede mit eigenem Koordinatensystem).</translation>
    </message>
    <message>
        <source>This cell&apos;s configuration defines no compensation zones: the whole part is one frame (run step 4 as usual).</source>
        <translation>Die Konfiguration dieser Zelle definiert keine Kompensationszonen: das ganze Werkstück ist ein Koordinatensystem (Schritt 4 wie gewohnt ausführen).</translation>
    </message>
    <message>
        <source>cell configuration: %s: </source>
        <translation>Zellenkonfiguration: %s: </translation>
    </message>
    <message>
        <source>There is no base-detection run %d in this session.</source>
        <translation>In dieser Sitzung gibt es keinen Basiserkennungslauf %d.</translation>
    </message>
    <message>
        <source>Run %d is out of date (steps 1-3 were measured again after it): measure step 4 again instead.</source>
        <translation>Lauf %d ist veraltet (die Schritte 1-3 wurden danach neu gemessen): messen Sie stattdessen Schritt 4 erneut.</translation>
    </message>
    <message>
        <source>Run %d is not stored in a session file, so it cannot be re-solved.</source>
        <translation>Lauf %d ist in keiner Sitzungsdatei gespeichert und kann daher nicht neu berechnet werden.</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is not a datum hole measured in run %d.</source>
        <translation>&apos;%s&apos; ist keine in Lauf %d gemessene Bezugsbohrung.</translation>
    </message>
    <message>
        <source>No frame could be solved after this change, so nothing was stored (</source>
        <translation>Nach dieser Änderung konnte kein Koordinatensystem berechnet werden, daher wurde nichts gespeichert (</translation>
    </message>
    <message>
        <source>%s (run %d from run %d)</source>
        <translation>%s (Lauf %d aus Lauf %d)</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is not a datum hole of this session&apos;s cell configuration.</source>
        <translation>&apos;%s&apos; ist keine Bezugsbohrung der Zellenkonfiguration dieser Sitzung.</translation>
    </message>
    <message>
        <source>%s could not be re-measured (%s); run %d is unchanged</source>
        <translation>%s konnte nicht nachgemessen werden (%s); Lauf %d bleibt unverändert</translation>
    </message>
    <message>
        <source>%s re-measured by %s: %s (measurement %lld supersedes %lld)</source>
        <translation>%s nachgemessen von %s: %s (Messung %lld ersetzt %lld)</translation>
    </message>
    <message>
        <source>%s is already excluded from run %d&apos;s frames.</source>
        <translation>%s ist aus den Koordinatensystemen von Lauf %d bereits ausgeschlossen.</translation>
    </message>
    <message>
        <source>%s is a check hole: it is not in the fit, so it cannot be excluded from it.</source>
        <translation>%s ist eine Kontrollbohrung: sie gehört nicht zur Ausgleichsrechnung und kann daher nicht daraus ausgeschlossen werden.</translation>
    </message>
    <message>
        <source>The two-hole method uses both of its holes; re-measure %s instead.</source>
        <translation>Das Zweilochverfahren verwendet beide Bohrungen; messen Sie %s stattdessen nach.</translation>
    </message>
    <message>
        <source>Excluding %s would leave %d fit hole; the three-hole methods need at least 3. Re-measure %s instead.</source>
        <translation>Ohne %s bliebe %d Ausgleichsbohrung; die Dreilochverfahren brauchen mindestens 3. Messen Sie %s stattdessen nach.</translation>
    </message>
    <message>
        <source>Excluding %s would leave %d fit holes; the three-hole methods need at least 3. Re-measure %s instead.</source>
        <translation>Ohne %s blieben %d Ausgleichsbohrungen; die Dreilochverfahren brauchen mindestens 3. Messen Sie %s stattdessen nach.</translation>
    </message>
    <message>
        <source>%s excluded from the fit by %s: %s</source>
        <translation>%s von %s aus der Ausgleichsrechnung ausgeschlossen: %s</translation>
    </message>
    <message>
        <source>%s is not excluded from run %d&apos;s frames.</source>
        <translation>%s ist aus den Koordinatensystemen von Lauf %d nicht ausgeschlossen.</translation>
    </message>
    <message>
        <source>%s included in the fit again by %s: %s</source>
        <translation>%s von %s wieder in die Ausgleichsrechnung aufgenommen: %s</translation>
    </message>
</context>
<context>
    <name>StepAttempt</name>
    <message>
        <source>The step was cancelled: %s. The robot made no further motion.</source>
        <translation>Der Schritt wurde abgebrochen: %s. Der Roboter hat keine weitere Bewegung ausgeführt.</translation>
    </message>
</context>
<context>
    <name>StreamChannel</name>
    <message>
        <source>: the connection was closed by drillcal before the reply arrived; retry the step.</source>
        <translation>: die Verbindung wurde von drillcal vor Eintreffen der Antwort geschlossen; wiederholen Sie den Schritt.</translation>
    </message>
    <message>
        <source>no reply within %d ms</source>
        <translation>keine Antwort innerhalb von %d ms</translation>
    </message>
    <message>
        <source>incomplete reply within %d ms (%zu bytes received)</source>
        <translation>unvollständige Antwort innerhalb von %d ms (%zu Bytes empfangen)</translation>
    </message>
    <message>
        <source>not sent because its %d ms ran out while earlier requests were being answered</source>
        <translation>nicht gesendet, weil seine %d ms abliefen, während frühere Anfragen beantwortet wurden</translation>
    </message>
    <message>
        <source>no connection within %d ms</source>
        <translation>keine Verbindung innerhalb von %d ms</translation>
    </message>
</context>
<context>
    <name>UserStore</name>
    <message>
        <source>There is no user &apos;%s&apos; on this PC.</source>
        <translation>Auf diesem PC gibt es keinen Benutzer &apos;%s&apos;.</translation>
    </message>
    <message>
        <source>Refused: the wrong password could not be recorded. </source>
        <translation>Abgelehnt: das falsche Passwort konnte nicht aufgezeichnet werden. </translation>
    </message>
    <message>
        <source>Refused: the sign-in could not be recorded. </source>
        <translation>Abgelehnt: die Anmeldung konnte nicht aufgezeichnet werden. </translation>
    </message>
    <message>
        <source>The users file %s has users already: only an administrator adds users (--admin NAME).</source>
        <translation>Die Benutzerdatei %s enthält bereits Benutzer: nur ein Administrator legt Benutzer an (--admin NAME).</translation>
    </message>
    <message>
        <source>There is a user &apos;%s&apos; already.</source>
        <translation>Es gibt bereits einen Benutzer &apos;%s&apos;.</translation>
    </message>
    <message>
        <source>There is no user &apos;%s&apos;.</source>
        <translation>Es gibt keinen Benutzer &apos;%s&apos;.</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is the last administrator: add another one first.</source>
        <translation>&apos;%s&apos; ist der letzte Administrator: legen Sie zuerst einen weiteren an.</translation>
    </message>
</context>
<context>
    <name>WriterLock</name>
    <message>
        <source>cannot write session &apos;%s&apos;: its lock file &apos;%s&apos; cannot be created (</source>
        <translation>Sitzung &apos;%s&apos; kann nicht geschrieben werden: ihre Sperrdatei &apos;%s&apos; kann nicht angelegt werden (</translation>
    </message>
    <message>
        <source>cannot lock session &apos;%s&apos; for writing (</source>
        <translation>Sitzung &apos;%s&apos; kann nicht zum Schreiben gesperrt werden (</translation>
    </message>
    <message>
        <source>session &apos;%s&apos; is open for writing in another program</source>
        <translation>Sitzung &apos;%s&apos; ist in einem anderen Programm zum Schreiben geöffnet</translation>
    </message>
    <message>
        <source>session &apos;%s&apos; is open for writing by %s</source>
        <translation>Sitzung &apos;%s&apos; ist zum Schreiben geöffnet von %s</translation>
    </message>
    <message>
        <source>close it there first (it was not changed)</source>
        <translation>schließen Sie sie zuerst dort (sie wurde nicht geändert)</translation>
    </message>
    <message>
        <source>cannot lock session &apos;%s&apos; for writing: its lock file keeps being replaced</source>
        <translation>Sitzung &apos;%s&apos; kann nicht zum Schreiben gesperrt werden: ihre Sperrdatei wird ständig ersetzt</translation>
    </message>
</context>
<context>
    <name>drillcal</name>
    <message>
        <source>measurement plan: </source>
        <translation>Messplan: </translation>
    </message>
    <message>
        <source>the repeats per hole must be at least 1</source>
        <translation>die Wiederholungen je Bohrung müssen mindestens 1 sein</translation>
    </message>
    <message>
        <source>one predicted capture per datum hole is needed</source>
        <translation>je Bezugsbohrung wird eine vorhergesagte Aufnahme benötigt</translation>
    </message>
    <message>
        <source>there are no program holes to predict the error at</source>
        <translation>es gibt keine Programmbohrungen, für die der Fehler vorhergesagt werden kann</translation>
    </message>
    <message>
        <source>the program hole tolerance must be a positive number</source>
        <translation>die Toleranz der Programmbohrungen muss eine positive Zahl sein</translation>
    </message>
    <message>
        <source>the predicted captures are not in the datum holes&apos; order</source>
        <translation>die vorhergesagten Aufnahmen stehen nicht in der Reihenfolge der Bezugsbohrungen</translation>
    </message>
    <message>
        <source>the frame&apos;s covariance could not be computed for this plan (</source>
        <translation>die Kovarianz des Koordinatensystems konnte für diesen Plan nicht berechnet werden (</translation>
    </message>
    <message>
        <source>degenerate geometry</source>
        <translation>entartete Geometrie</translation>
    </message>
    <message>
        <source>beyond %c3 sigma: %.6g is above the control limit %.6g (%.1f sigma)</source>
        <translation>jenseits %c3 sigma: %.6g liegt über der Eingriffsgrenze %.6g (%.1f sigma)</translation>
    </message>
    <message>
        <source>beyond %c3 sigma: %.6g is below the control limit %.6g (%.1f sigma)</source>
        <translation>jenseits %c3 sigma: %.6g liegt unter der Eingriffsgrenze %.6g (%.1f sigma)</translation>
    </message>
    <message>
        <source>2 of the last 3 points beyond %c2 sigma (above %.6g)</source>
        <translation>2 der letzten 3 Punkte jenseits %c2 sigma (über %.6g)</translation>
    </message>
    <message>
        <source>2 of the last 3 points beyond %c2 sigma (below %.6g)</source>
        <translation>2 der letzten 3 Punkte jenseits %c2 sigma (unter %.6g)</translation>
    </message>
    <message>
        <source>4 of the last 5 points beyond %c1 sigma (above %.6g)</source>
        <translation>4 der letzten 5 Punkte jenseits %c1 sigma (über %.6g)</translation>
    </message>
    <message>
        <source>4 of the last 5 points beyond %c1 sigma (below %.6g)</source>
        <translation>4 der letzten 5 Punkte jenseits %c1 sigma (unter %.6g)</translation>
    </message>
    <message>
        <source>the last 8 points all above the centre line %.6g</source>
        <translation>die letzten 8 Punkte alle über der Mittellinie %.6g</translation>
    </message>
    <message>
        <source>the last 8 points all below the centre line %.6g</source>
        <translation>die letzten 8 Punkte alle unter der Mittellinie %.6g</translation>
    </message>
    <message>
        <source>a control chart needs a baseline of at least 2 points (got %d)</source>
        <translation>eine Regelkarte braucht eine Basis von mindestens 2 Punkten (erhalten: %d)</translation>
    </message>
    <message>
        <source>control chart: point %zu of %zu is not a finite number</source>
        <translation>Regelkarte: Punkt %zu von %zu ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>limits not yet established: %d of the %d checks they need</source>
        <translation>Grenzen noch nicht festgelegt: %d der %d benötigten Prüfungen</translation>
    </message>
    <message>
        <source>limits not established: the first %d checks are all %.6g (no scatter to judge against)</source>
        <translation>Grenzen nicht festgelegt: die ersten %d Prüfungen sind alle %.6g (keine Streuung als Maßstab)</translation>
    </message>
    <message>
        <source>uncertainty budget: </source>
        <translation>Unsicherheitsbudget: </translation>
    </message>
    <message>
        <source>no measured hole</source>
        <translation>keine gemessene Bohrung</translation>
    </message>
    <message>
        <source>the robot repeatability must be zero or a positive number</source>
        <translation>die Wiederholgenauigkeit des Roboters muss null oder eine positive Zahl sein</translation>
    </message>
    <message>
        <source>the robot&apos;s absolute accuracy must be zero or a positive number</source>
        <translation>die Absolutgenauigkeit des Roboters muss null oder eine positive Zahl sein</translation>
    </message>
    <message>
        <source>the datum hole tolerance must be zero or a positive number</source>
        <translation>die Toleranz der Bezugsbohrungen muss null oder eine positive Zahl sein</translation>
    </message>
    <message>
        <source>hole &apos;%s&apos; has a negative or non-finite uncertainty</source>
        <translation>Bohrung &apos;%s&apos; hat eine negative oder nicht endliche Unsicherheit</translation>
    </message>
    <message>
        <source>hole &apos;%s&apos; has a non-finite observation</source>
        <translation>Bohrung &apos;%s&apos; hat eine nicht endliche Beobachtung</translation>
    </message>
    <message>
        <source>detector fit, up to %.3g px per axis</source>
        <translation>Detektoranpassung, bis %.3g px je Achse</translation>
    </message>
    <message>
        <source>laser noise of the averaged reading, up to %.3g mm</source>
        <translation>Laserrauschen des gemittelten Messwerts, bis %.3g mm</translation>
    </message>
    <message>
        <source>declared RP %.3g mm (ISO 9283) = %.3g mm per axis</source>
        <translation>angegebene RP %.3g mm (ISO 9283) = %.3g mm je Achse</translation>
    </message>
    <message>
        <source>declared %.3g deg per axis</source>
        <translation>angegeben %.3g deg je Achse</translation>
    </message>
    <message>
        <source>declared absolute orientation error %.3g deg per axis (1 sigma)</source>
        <translation>angegebener absoluter Orientierungsfehler %.3g deg je Achse (1 sigma)</translation>
    </message>
    <message>
        <source>declared absolute error gradient %.3g mm/m (1 sigma per component)</source>
        <translation>angegebener Absolutfehler-Gradient %.3g mm/m (1 sigma je Komponente)</translation>
    </message>
    <message>
        <source>plate scale: %.3g px/mm</source>
        <translation>Plattenmaßstab: %.3g px/mm</translation>
    </message>
    <message>
        <source>position calibration: %.3g mm per axis</source>
        <translation>Positionskalibrierung: %.3g mm je Achse</translation>
    </message>
    <message>
        <source>direction calibration: %.3g deg</source>
        <translation>Richtungskalibrierung: %.3g deg</translation>
    </message>
    <message>
        <source>laser calibration: %.3g deg</source>
        <translation>Laserkalibrierung: %.3g deg</translation>
    </message>
    <message>
        <source>laser zero: %.3g mm</source>
        <translation>Laser-Nullabgleich: %.3g mm</translation>
    </message>
    <message>
        <source>datum_hole_tolerance_mm = +/-%.3g mm (2 sigma per axis)</source>
        <translation>datum_hole_tolerance_mm = +/-%.3g mm (2 sigma je Achse)</translation>
    </message>
    <message>
        <source>every input has zero uncertainty</source>
        <translation>jede Eingangsgröße hat die Unsicherheit null</translation>
    </message>
    <message>
        <source>fit residual RMS %.3f mm is above %.3f mm: re-measure the holes with the largest residuals</source>
        <translation>Ausgleichs-Residuum RMS %.3f mm liegt über %.3f mm: messen Sie die Bohrungen mit den größten Residuen nach</translation>
    </message>
    <message>
        <source>fit residual RMS %.3f mm is above %.3f mm: the measurement or the nominal data is wrong</source>
        <translation>Ausgleichs-Residuum RMS %.3f mm liegt über %.3f mm: die Messung oder die Solldaten sind falsch</translation>
    </message>
    <message>
        <source>largest hole residual %.3f mm is above %.3f mm</source>
        <translation>größtes Bohrungsresiduum %.3f mm liegt über %.3f mm</translation>
    </message>
    <message>
        <source>largest hole residual %.3f mm is above %.3f mm: a hole is mis-measured or out of tolerance</source>
        <translation>größtes Bohrungsresiduum %.3f mm liegt über %.3f mm: eine Bohrung ist falsch gemessen oder außer Toleranz</translation>
    </message>
    <message>
        <source>distance %s-%s differs from nominal by %.3f mm (above %.3f mm)</source>
        <translation>Abstand %s-%s weicht um %.3f mm vom Sollwert ab (über %.3f mm)</translation>
    </message>
    <message>
        <source>distance %s-%s differs from nominal by %.3f mm (above %.3f mm): one of these holes is mis-measured</source>
        <translation>Abstand %s-%s weicht um %.3f mm vom Sollwert ab (über %.3f mm): eine dieser Bohrungen ist falsch gemessen</translation>
    </message>
    <message>
        <source>%zu of %zu program holes are above %.3f mm</source>
        <translation>%zu von %zu Programmbohrungen liegen über %.3f mm</translation>
    </message>
    <message>
        <source>predicted error %.3f mm rms radial (95 %% within %.3f mm) at program hole %zu (X %.1f Y %.1f Z %.1f), above %.3f mm</source>
        <translation>vorhergesagter Fehler %.3f mm rms radial (95 %% innerhalb %.3f mm) an Programmbohrung %zu (X %.1f Y %.1f Z %.1f), über %.3f mm</translation>
    </message>
    <message>
        <source>predicted error %.3f mm rms radial (95 %% within %.3f mm) at program hole %zu (X %.1f Y %.1f Z %.1f), above %.3f mm: the datum holes do not constrain the frame well enough there</source>
        <translation>vorhergesagter Fehler %.3f mm rms radial (95 %% innerhalb %.3f mm) an Programmbohrung %zu (X %.1f Y %.1f Z %.1f), über %.3f mm: die Bezugsbohrungen bestimmen das Koordinatensystem dort nicht gut genug</translation>
    </message>
    <message>
        <source>the residuals are %.1fx the uncertainty budget&apos;s (chi-square %.1f on %d degrees of freedom, p = %.2g): a hole is mis-measured, or the budget understates an input (the robot&apos;s declared repeatability, a calibration)</source>
        <translation>die Residuen sind das %.1f-fache des Unsicherheitsbudgets (Chi-Quadrat %.1f bei %d Freiheitsgraden, p = %.2g): eine Bohrung ist falsch gemessen, oder das Budget unterschätzt eine Eingangsgröße (die angegebene Wiederholgenauigkeit des Roboters, eine Kalibrierung)</translation>
    </message>
    <message>
        <source>the predicted errors do not hold</source>
        <translation>die vorhergesagten Fehler gelten nicht</translation>
    </message>
    <message>
        <source>the residuals are %.1fx the uncertainty budget&apos;s (chi-square %.1f on %d degrees of freedom, p = %.2g): check the holes with the largest residuals and the robot&apos;s declared repeatability</source>
        <translation>die Residuen sind das %.1f-fache des Unsicherheitsbudgets (Chi-Quadrat %.1f bei %d Freiheitsgraden, p = %.2g): prüfen Sie die Bohrungen mit den größten Residuen und die angegebene Wiederholgenauigkeit des Roboters</translation>
    </message>
    <message>
        <source>hole %s is the likely outlier: its residual %.3f mm is %.1fx its predicted sigma (p = %.2g over %d fit holes): re-measure it, or exclude it and re-solve</source>
        <translation>Bohrung %s ist der wahrscheinliche Ausreißer: ihr Residuum %.3f mm ist das %.1f-fache ihres vorhergesagten sigma (p = %.2g über %d Ausgleichsbohrungen): messen Sie sie nach, oder schließen Sie sie aus und berechnen Sie neu</translation>
    </message>
    <message>
        <source>the frame shifts the part by %.1f mm at %s, beyond the plausible %.0f mm: check the nominal data and the fixture</source>
        <translation>das Koordinatensystem verschiebt das Werkstück um %.1f mm an %s, mehr als die plausiblen %.0f mm: prüfen Sie die Solldaten und die Vorrichtung</translation>
    </message>
    <message>
        <source>the frame shifts the part by %.1f mm (at the robot-base origin), beyond the plausible %.0f mm: check the nominal data and the fixture</source>
        <translation>das Koordinatensystem verschiebt das Werkstück um %.1f mm (am Ursprung der Roboterbasis), mehr als die plausiblen %.0f mm: prüfen Sie die Solldaten und die Vorrichtung</translation>
    </message>
    <message>
        <source>the frame turns the part by %.2f deg, beyond the plausible %.1f deg: check the nominal data and the fixture</source>
        <translation>das Koordinatensystem dreht das Werkstück um %.2f deg, mehr als die plausiblen %.1f deg: prüfen Sie die Solldaten und die Vorrichtung</translation>
    </message>
    <message>
        <source>three fit holes leave no redundancy: their residuals show only the shape error of the hole pattern (gated by the hole distances); only check holes test the frame itself</source>
        <translation>drei Ausgleichsbohrungen lassen keine Überbestimmung: ihre Residuen zeigen nur den Formfehler des Bohrbilds (geprüft über die Bohrungsabstände); nur Kontrollbohrungen prüfen das Koordinatensystem selbst</translation>
    </message>
    <message>
        <source>all residuals, hole distances and predicted errors are within limits</source>
        <translation>alle Residuen, Bohrungsabstände und vorhergesagten Fehler liegen innerhalb der Grenzen</translation>
    </message>
    <message>
        <source>datum hole %s</source>
        <translation>Bezugsbohrung %s</translation>
    </message>
    <message>
        <source>program hole %zu</source>
        <translation>Programmbohrung %zu</translation>
    </message>
    <message>
        <source>the two-hole frame is built from its holes: their residuals show only the shape error of the hole pattern (gated by the hole distances); only check holes test the frame itself</source>
        <translation>das Koordinatensystem des Zweilochverfahrens wird aus seinen Bohrungen gebildet: ihre Residuen zeigen nur den Formfehler des Bohrbilds (geprüft über die Bohrungsabstände); nur Kontrollbohrungen prüfen das Koordinatensystem selbst</translation>
    </message>
    <message>
        <source>the direct frame is built from its holes: their residuals show only the shape error of the hole pattern (gated by the hole distances); only check holes test the frame itself</source>
        <translation>das direkte Koordinatensystem wird aus seinen Bohrungen gebildet: ihre Residuen zeigen nur den Formfehler des Bohrbilds (geprüft über die Bohrungsabstände); nur Kontrollbohrungen prüfen das Koordinatensystem selbst</translation>
    </message>
    <message>
        <source>the fit holes are nearly collinear (width/length %.3f): the rotation about the line through them is poorly determined; add a hole off that line</source>
        <translation>die Bohrungen der Anpassung liegen fast auf einer Linie (Breite/Länge %.3f): die Drehung um diese Linie ist schlecht bestimmt; eine Bohrung abseits der Linie hinzufügen</translation>
    </message>
    <message>
        <source>the fit holes are clustered (rms spread %.1f mm) %.0f mm from the robot base origin (lever arm %.0f:1): the X, Y, Z of the frame are a long extrapolation and vary strongly with tiny rotation changes; judge it by the residuals and predicted errors at the program&apos;s holes</source>
        <translation>die Bohrungen der Anpassung liegen dicht beieinander (RMS-Streuung %.1f mm) %.0f mm vom Ursprung der Roboterbasis (Hebelarm %.0f:1): X, Y, Z des Rahmens sind eine weite Extrapolation und ändern sich stark mit kleinsten Drehungen; nach den Residuen und den vorhergesagten Fehlern an den Programmbohrungen beurteilen</translation>
    </message>
    <message>
        <source>two-hole method: the rotation about the P1 normal rests on P1-&gt;P2 alone and the tilt on one measured normal; use three holes when the part allows it</source>
        <translation>Zweilochverfahren: die Drehung um die Normale in P1 beruht allein auf P1-&gt;P2 und die Neigung auf einer gemessenen Normalen; drei Bohrungen verwenden, wo das Bauteil es zulässt</translation>
    </message>
    <message>
        <source>surface normal at %s</source>
        <translation>Flächennormale in %s</translation>
    </message>
    <message>
        <source>two of the three datum holes coincide; a frame needs three distinct holes</source>
        <translation>zwei der drei Bezugsbohrungen fallen zusammen; ein Rahmen braucht drei verschiedene Bohrungen</translation>
    </message>
    <message>
        <source>the three datum holes are collinear (angle at P1 %.4f deg); pick holes that span a triangle</source>
        <translation>die drei Bezugsbohrungen liegen auf einer Geraden (Winkel an P1 %.4f deg); wählen Sie Bohrungen, die ein Dreieck aufspannen</translation>
    </message>
    <message>
        <source>P1 and P2 coincide; the two-hole method needs two distinct holes</source>
        <translation>P1 und P2 fallen zusammen; das Zweilochverfahren braucht zwei verschiedene Bohrungen</translation>
    </message>
    <message>
        <source>the surface normal at P1 is missing or not a unit vector</source>
        <translation>die Flächennormale an P1 fehlt oder ist kein Einheitsvektor</translation>
    </message>
    <message>
        <source>P1-&gt;P2 is parallel to the surface normal at P1; the two-hole method needs P2 beside P1 on the surface</source>
        <translation>P1-&gt;P2 ist parallel zur Flächennormale an P1; das Zweilochverfahren braucht P2 neben P1 auf der Oberfläche</translation>
    </message>
    <message>
        <source>a least-squares frame needs at least three holes</source>
        <translation>ein Ausgleichsrahmen braucht mindestens drei Bohrungen</translation>
    </message>
    <message>
        <source>the fit holes are collinear or coincide; the rotation about their line is undetermined</source>
        <translation>die Ausgleichsbohrungen liegen auf einer Geraden oder fallen zusammen; die Drehung um ihre Gerade ist unbestimmt</translation>
    </message>
    <message>
        <source>nominal hole &apos;%s&apos;</source>
        <translation>Sollbohrung &apos;%s&apos;</translation>
    </message>
    <message>
        <source>measured hole &apos;%s&apos;</source>
        <translation>gemessene Bohrung &apos;%s&apos;</translation>
    </message>
    <message>
        <source>nominal list has a hole without id</source>
        <translation>die Sollliste hat eine Bohrung ohne Kennung</translation>
    </message>
    <message>
        <source>measured list has a hole without id</source>
        <translation>die Messliste hat eine Bohrung ohne Kennung</translation>
    </message>
    <message>
        <source>nominal list has duplicate id &apos;%s&apos;</source>
        <translation>die Sollliste hat die Kennung &apos;%s&apos; doppelt</translation>
    </message>
    <message>
        <source>measured list has duplicate id &apos;%s&apos;</source>
        <translation>die Messliste hat die Kennung &apos;%s&apos; doppelt</translation>
    </message>
    <message>
        <source> has a non-finite coordinate</source>
        <translation> hat eine nicht endliche Koordinate</translation>
    </message>
    <message>
        <source> has a weight that is not a positive number</source>
        <translation> hat ein Gewicht, das keine positive Zahl ist</translation>
    </message>
    <message>
        <source> has a non-finite normal</source>
        <translation> hat eine nicht endliche Normale</translation>
    </message>
    <message>
        <source> has a normal of length %.6f; give a unit vector</source>
        <translation> hat eine Normale der Länge %.6f; geben Sie einen Einheitsvektor an</translation>
    </message>
    <message>
        <source>measured hole &apos;%s&apos; has no nominal hole with that id</source>
        <translation>die gemessene Bohrung &apos;%s&apos; hat keine Sollbohrung mit dieser Kennung</translation>
    </message>
    <message>
        <source>nominal hole(s) %s were not measured</source>
        <translation>Sollbohrung(en) %s wurden nicht gemessen</translation>
    </message>
    <message>
        <source>nominal holes: </source>
        <translation>Sollbohrungen: </translation>
    </message>
    <message>
        <source>measured holes: </source>
        <translation>gemessene Bohrungen: </translation>
    </message>
    <message>
        <source>the Ceres refinement (no loss) stopped after %d iterations without converging (%s): the frame is the plain least-squares fit</source>
        <translation>die Ceres-Verfeinerung (ohne Verlustfunktion) endete nach %d Iterationen ohne Konvergenz (%s): der Rahmen ist die einfache Ausgleichslösung</translation>
    </message>
    <message>
        <source>the Ceres refinement (%s loss) stopped after %d iterations without converging (%s): the frame is the plain least-squares fit</source>
        <translation>die Ceres-Verfeinerung (Verlustfunktion %s) endete nach %d Iterationen ohne Konvergenz (%s): der Rahmen ist die einfache Ausgleichslösung</translation>
    </message>
    <message>
        <source>the hole covariance has no rows for fit hole &apos;%s&apos;</source>
        <translation>die Bohrungskovarianz hat keine Zeilen für die Ausgleichsbohrung &apos;%s&apos;</translation>
    </message>
    <message>
        <source>the covariance could not be computed: the geometry is too close to degenerate</source>
        <translation>die Kovarianz konnte nicht berechnet werden: die Geometrie ist zu nahe an der Entartung</translation>
    </message>
    <message>
        <source>the direct method needs three holes P1, P2, P3; got %zu</source>
        <translation>das direkte Verfahren braucht drei Bohrungen P1, P2, P3; vorhanden: %zu</translation>
    </message>
    <message>
        <source>the two-hole method needs two holes P1, P2; got %zu</source>
        <translation>das Zweilochverfahren braucht zwei Bohrungen P1, P2; vorhanden: %zu</translation>
    </message>
    <message>
        <source>the two-hole method needs the nominal surface normal at &apos;%s&apos;</source>
        <translation>das Zweilochverfahren braucht die Soll-Flächennormale an &apos;%s&apos;</translation>
    </message>
    <message>
        <source>the two-hole method needs the measured surface normal at &apos;%s&apos;</source>
        <translation>das Zweilochverfahren braucht die gemessene Flächennormale an &apos;%s&apos;</translation>
    </message>
    <message>
        <source>least squares needs at least three fit holes; got %zu</source>
        <translation>die Ausgleichsrechnung braucht mindestens drei Ausgleichsbohrungen; vorhanden: %zu</translation>
    </message>
</context>
<context>
    <name>drillcal::auth</name>
    <message>
        <source>it cannot be read</source>
        <translation>sie kann nicht gelesen werden</translation>
    </message>
    <message>
        <source>Cannot create the folder of the users file %s: </source>
        <translation>Der Ordner der Benutzerdatei %s kann nicht angelegt werden: </translation>
    </message>
    <message>
        <source>Cannot write the users file %s: </source>
        <translation>Die Benutzerdatei %s kann nicht geschrieben werden: </translation>
    </message>
    <message>
        <source>Cannot write the users file %s to disk.</source>
        <translation>Die Benutzerdatei %s kann nicht auf den Datenträger geschrieben werden.</translation>
    </message>
    <message>
        <source>Cannot replace the users file %s: </source>
        <translation>Die Benutzerdatei %s kann nicht ersetzt werden: </translation>
    </message>
    <message>
        <source>libsodium could not be initialised.</source>
        <translation>libsodium konnte nicht initialisiert werden.</translation>
    </message>
    <message>
        <source>The password could not be hashed (argon2id needs 64 MiB of memory).</source>
        <translation>Das Passwort konnte nicht gehasht werden (argon2id braucht 64 MiB Speicher).</translation>
    </message>
    <message>
        <source>accept a result that is not green</source>
        <translation>ein nicht grünes Ergebnis annehmen</translation>
    </message>
    <message>
        <source>override the head check</source>
        <translation>die Kopfprüfung übersteuern</translation>
    </message>
    <message>
        <source>override the plausibility gate</source>
        <translation>die Plausibilitätsprüfung übersteuern</translation>
    </message>
    <message>
        <source>re-solve a base detection</source>
        <translation>eine Basiserkennung neu berechnen</translation>
    </message>
    <message>
        <source>change the tolerances</source>
        <translation>die Toleranzen ändern</translation>
    </message>
    <message>
        <source>sign the writing of a frame to the robot</source>
        <translation>das Schreiben eines Koordinatensystems in den Roboter freigeben</translation>
    </message>
    <message>
        <source>manage users</source>
        <translation>Benutzer verwalten</translation>
    </message>
    <message>
        <source>do this</source>
        <translation>dies tun</translation>
    </message>
    <message>
        <source>operator</source>
        <translation>Bediener</translation>
    </message>
    <message>
        <source>engineer</source>
        <translation>Ingenieur</translation>
    </message>
    <message>
        <source>administrator</source>
        <translation>Administrator</translation>
    </message>
</context>
<context>
    <name>drillcal::budget_input</name>
    <message>
        <source>hole centre in the image (detector fit)</source>
        <translation>Bohrungsmitte im Bild (Detektoranpassung)</translation>
    </message>
    <message>
        <source>laser reading at the hole</source>
        <translation>Lasermesswert an der Bohrung</translation>
    </message>
    <message>
        <source>robot position repeatability at the hole</source>
        <translation>Positions-Wiederholgenauigkeit des Roboters an der Bohrung</translation>
    </message>
    <message>
        <source>robot orientation repeatability at the hole</source>
        <translation>Orientierungs-Wiederholgenauigkeit des Roboters an der Bohrung</translation>
    </message>
    <message>
        <source>pixel scale (plate scale)</source>
        <translation>Pixelmaßstab (Plattenmaßstab)</translation>
    </message>
    <message>
        <source>spindle offset (position calibration)</source>
        <translation>Spindelversatz (Positionskalibrierung)</translation>
    </message>
    <message>
        <source>camera rotation (direction calibration)</source>
        <translation>Kameradrehung (Richtungskalibrierung)</translation>
    </message>
    <message>
        <source>laser beam angle (laser calibration)</source>
        <translation>Laserstrahlwinkel (Laserkalibrierung)</translation>
    </message>
    <message>
        <source>laser zero s_z0</source>
        <translation>Laser-Nullabgleich s_z0</translation>
    </message>
    <message>
        <source>robot absolute orientation error over the measuring lever</source>
        <translation>absoluter Orientierungsfehler des Roboters über den Messhebel</translation>
    </message>
    <message>
        <source>robot absolute position error over the part (its non-rigid part)</source>
        <translation>absoluter Positionsfehler des Roboters über das Werkstück (sein nicht starrer Anteil)</translation>
    </message>
    <message>
        <source>datum hole position tolerance (nominal data)</source>
        <translation>Positionstoleranz der Bezugsbohrungen (Solldaten)</translation>
    </message>
</context>
<context>
    <name>drillcal::devices</name>
    <message>
        <source>check the RS-232C cable, the port name, that your user may open it (group dialout) and the baud rate set on the DL-RS1A</source>
        <translation>prüfen Sie das RS-232C-Kabel, den Portnamen, ob Ihr Benutzer ihn öffnen darf (Gruppe dialout) und die am DL-RS1A eingestellte Baudrate</translation>
    </message>
    <message>
        <source>check the network cable, the DL-EN1&apos;s IP address and port (64000 by default) and that no other program holds its only connection</source>
        <translation>prüfen Sie das Netzwerkkabel, IP-Adresse und Port des DL-EN1 (standardmäßig 64000) und ob kein anderes Programm seine einzige Verbindung belegt</translation>
    </message>
    <message>
        <source>check the cable, the baud rate (9600 8N1 by default) and that the DL-RS1A is powered</source>
        <translation>prüfen Sie das Kabel, die Baudrate (standardmäßig 9600 8N1) und ob der DL-RS1A eingeschaltet ist</translation>
    </message>
    <message>
        <source>check that the DL-EN1 is powered and its amplifiers are connected</source>
        <translation>prüfen Sie, ob der DL-EN1 eingeschaltet ist und seine Verstärker angeschlossen sind</translation>
    </message>
    <message>
        <source>check the baud rate and that the port belongs to the DL-RS1A</source>
        <translation>prüfen Sie die Baudrate und ob der Port zum DL-RS1A gehört</translation>
    </message>
    <message>
        <source>check that the address belongs to a DL-EN1</source>
        <translation>prüfen Sie, ob die Adresse zu einem DL-EN1 gehört</translation>
    </message>
    <message>
        <source> (sensor %d): out of range: </source>
        <translation> (Sensor %d): außerhalb des Messbereichs: </translation>
    </message>
    <message>
        <source> (sensor %d): error: </source>
        <translation> (Sensor %d): Fehler: </translation>
    </message>
    <message>
        <source>check the network cable and the controller&apos;s IP address, that KUKAVARPROXY runs on the controller and that its port (7000) is open in the controller&apos;s NAT settings</source>
        <translation>prüfen Sie das Netzwerkkabel und die IP-Adresse der Steuerung, ob KUKAVARPROXY auf der Steuerung läuft und ob sein Port (7000) in den NAT-Einstellungen der Steuerung offen ist</translation>
    </message>
    <message>
        <source>check that the address and port are the controller&apos;s (another device may listen there without answering KUKAVARPROXY requests), that KUKAVARPROXY is still running on the controller and the network is not overloaded</source>
        <translation>prüfen Sie, ob Adresse und Port zur Steuerung gehören (ein anderes Gerät kann dort lauschen, ohne KUKAVARPROXY-Anfragen zu beantworten), ob KUKAVARPROXY auf der Steuerung noch läuft und das Netzwerk nicht überlastet ist</translation>
    </message>
    <message>
        <source>check that the address and port belong to KUKAVARPROXY</source>
        <translation>prüfen Sie, ob Adresse und Port zu KUKAVARPROXY gehören</translation>
    </message>
    <message>
        <source>: the robot cannot move: </source>
        <translation>: der Roboter kann nicht fahren: </translation>
    </message>
    <message>
        <source>its operating mode $MODE_OP reads &apos;%s&apos;; select T1 on the pendant&apos;s mode selector</source>
        <translation>seine Betriebsart $MODE_OP lautet &apos;%s&apos;; wählen Sie T1 am Betriebsartenwahlschalter des Handbediengeräts</translation>
    </message>
    <message>
        <source>the drives are off ($PERI_RDY FALSE): close the safety circuit, acknowledge the messages and switch the drives on</source>
        <translation>die Antriebe sind aus ($PERI_RDY FALSE): schließen Sie den Sicherheitskreis, quittieren Sie die Meldungen und schalten Sie die Antriebe ein</translation>
    </message>
    <message>
        <source>a stop message is active ($STOPMESS): read the controller&apos;s message window, remove the cause and acknowledge it</source>
        <translation>eine Stoppmeldung ist aktiv ($STOPMESS): lesen Sie das Meldungsfenster der Steuerung, beheben Sie die Ursache und quittieren Sie sie</translation>
    </message>
    <message>
        <source>the program override $OV_PRO is %d %%: raise it on the pendant (T1: 10 to 100 %%)</source>
        <translation>der Programm-Override $OV_PRO ist %d %%: erhöhen Sie ihn am Handbediengerät (T1: 10 bis 100 %%)</translation>
    </message>
    <message>
        <source>the helper program DRILLCAL_MOVE is not selected ($PRO_STATE1 %s): select it and start it (</source>
        <translation>das Hilfsprogramm DRILLCAL_MOVE ist nicht angewählt ($PRO_STATE1 %s): wählen Sie es an und starten Sie es (</translation>
    </message>
    <message>
        <source>the helper program DRILLCAL_MOVE is not running ($PRO_STATE1 %s): select it and start it (</source>
        <translation>das Hilfsprogramm DRILLCAL_MOVE läuft nicht ($PRO_STATE1 %s): wählen Sie es an und starten Sie es (</translation>
    </message>
    <message>
        <source>: not written: the controller is in %s (automatic); a base is only written in T1 or T2, with the program stopped (or allow it in the cell configuration)</source>
        <translation>: nicht geschrieben: die Steuerung ist in %s (Automatik); eine Basis wird nur in T1 oder T2 bei gestopptem Programm geschrieben (oder erlauben Sie es in der Zellenkonfiguration)</translation>
    </message>
    <message>
        <source>: not written: the controller&apos;s operating mode could not be read</source>
        <translation>: nicht geschrieben: die Betriebsart der Steuerung konnte nicht gelesen werden</translation>
    </message>
    <message>
        <source>check the network cable, the camera&apos;s IP address and that Native Mode (telnet, port 23) is enabled</source>
        <translation>prüfen Sie das Netzwerkkabel, die IP-Adresse der Kamera und ob Native Mode (telnet, Port 23) aktiviert ist</translation>
    </message>
    <message>
        <source>check that the camera is online, its job is loaded and its trigger is set to Manual or Network</source>
        <translation>prüfen Sie, ob die Kamera online ist, ihr Job geladen ist und ihr Trigger auf Manual oder Network steht</translation>
    </message>
    <message>
        <source>check that the address belongs to an In-Sight camera&apos;s Native Mode port</source>
        <translation>prüfen Sie, ob die Adresse zum Native-Mode-Port einer In-Sight-Kamera gehört</translation>
    </message>
    <message>
        <source>KUKA controller</source>
        <translation>KUKA-Steuerung</translation>
    </message>
    <message>
        <source>In-Sight camera</source>
        <translation>In-Sight-Kamera</translation>
    </message>
    <message>
        <source>the reply to %s is not a Keyence reply (&apos;%s&apos;)</source>
        <translation>die Antwort auf %s ist keine Keyence-Antwort (&apos;%s&apos;)</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is not a DL-EN1 value (sign and 9 digits)</source>
        <translation>&apos;%s&apos; ist kein DL-EN1-Wert (Vorzeichen und 9 Ziffern)</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is not a DL-EN1 value (sign and 9 digits; it has %zu: a truncated or corrupted reply, never read as a distance)</source>
        <translation>&apos;%s&apos; ist kein DL-EN1-Wert (Vorzeichen und 9 Ziffern; er hat %zu: eine abgeschnittene oder verfälschte Antwort, nie als Abstand gelesen)</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is not a DL-EN1 value (sign and 9 digits; beyond the range codes no reading exists)</source>
        <translation>&apos;%s&apos; ist kein DL-EN1-Wert (Vorzeichen und 9 Ziffern; jenseits der Bereichscodes gibt es keinen Messwert)</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is not a DL-RS1A value (e.g. +123.45)</source>
        <translation>&apos;%s&apos; ist kein DL-RS1A-Wert (z. B. +123.45)</translation>
    </message>
    <message>
        <source>the reply to %s is a malformed error reply (&apos;%s&apos;, expected ER,&lt;command&gt;,&lt;code&gt;)</source>
        <translation>die Antwort auf %s ist eine fehlerhafte Fehlerantwort (&apos;%s&apos;, erwartet ER,&lt;Befehl&gt;,&lt;Code&gt;)</translation>
    </message>
    <message>
        <source>the unit answered %s: </source>
        <translation>das Gerät antwortete %s: </translation>
    </message>
    <message>
        <source> (the error names %s, not %s)</source>
        <translation> (der Fehler nennt %s, nicht %s)</translation>
    </message>
    <message>
        <source>the M0 reply carries no values</source>
        <translation>die M0-Antwort enthält keine Werte</translation>
    </message>
    <message>
        <source>the MS reply does not hold status/value pairs</source>
        <translation>die MS-Antwort enthält keine Status/Wert-Paare</translation>
    </message>
    <message>
        <source>the SR reply does not echo ID %d and data number %d</source>
        <translation>die SR-Antwort wiederholt nicht ID %d und Datennummer %d</translation>
    </message>
    <message>
        <source>the FR reply does not echo ID %d and data number %d followed by the decimal position</source>
        <translation>die FR-Antwort wiederholt nicht ID %d und Datennummer %d, gefolgt von der Dezimalstelle</translation>
    </message>
    <message>
        <source>the FR reply&apos;s decimal position &apos;%s&apos; is not a number</source>
        <translation>die Dezimalstelle &apos;%s&apos; der FR-Antwort ist keine Zahl</translation>
    </message>
    <message>
        <source>the FR reply gives %d decimal places for sensor ID %d; amplifiers have 0 to %d, so no value of this unit can be trusted</source>
        <translation>die FR-Antwort nennt %d Nachkommastellen für Sensor-ID %d; Verstärker haben 0 bis %d, daher ist kein Wert dieses Geräts vertrauenswürdig</translation>
    </message>
    <message>
        <source>invalid command error</source>
        <translation>Fehler: ungültiger Befehl</translation>
    </message>
    <message>
        <source>the unit does not know the command</source>
        <translation>das Gerät kennt den Befehl nicht</translation>
    </message>
    <message>
        <source>check that the address belongs to a DL-EN1 and that its firmware supports the command</source>
        <translation>prüfen Sie, dass die Adresse zu einem DL-EN1 gehört und seine Firmware den Befehl kennt</translation>
    </message>
    <message>
        <source>data length error</source>
        <translation>Datenlängenfehler</translation>
    </message>
    <message>
        <source>the command did not arrive with the expected length</source>
        <translation>der Befehl kam nicht mit der erwarteten Länge an</translation>
    </message>
    <message>
        <source>check that nothing else writes to the unit&apos;s connection (commands end with CR LF)</source>
        <translation>prüfen Sie, dass nichts anderes auf die Verbindung des Geräts schreibt (Befehle enden mit CR LF)</translation>
    </message>
    <message>
        <source>number of parameters error</source>
        <translation>Fehler in der Parameteranzahl</translation>
    </message>
    <message>
        <source>the command had the wrong number of parameters</source>
        <translation>der Befehl hatte die falsche Anzahl Parameter</translation>
    </message>
    <message>
        <source>the command format is wrong; report it with the command shown</source>
        <translation>das Befehlsformat ist falsch; melden Sie es mit dem angezeigten Befehl</translation>
    </message>
    <message>
        <source>parameter error</source>
        <translation>Parameterfehler</translation>
    </message>
    <message>
        <source>no amplifier with that ID or no such data number (also sent while the amplifiers start up or are being reset)</source>
        <translation>kein Verstärker mit dieser ID oder keine solche Datennummer (auch gemeldet, während die Verstärker starten oder zurückgesetzt werden)</translation>
    </message>
    <message>
        <source>check the IDs on the amplifiers and the sensor ID configured in drillcal; after a power-on wait until the amplifiers show values and retry</source>
        <translation>prüfen Sie die IDs an den Verstärkern und die in drillcal eingestellte Sensor-ID; warten Sie nach dem Einschalten, bis die Verstärker Werte zeigen, und wiederholen Sie</translation>
    </message>
    <message>
        <source>communication error</source>
        <translation>Kommunikationsfehler</translation>
    </message>
    <message>
        <source>the unit detected a communication error</source>
        <translation>das Gerät hat einen Kommunikationsfehler erkannt</translation>
    </message>
    <message>
        <source>check the network cable and that the amplifiers are firmly attached to the unit</source>
        <translation>prüfen Sie das Netzwerkkabel und dass die Verstärker fest am Gerät sitzen</translation>
    </message>
    <message>
        <source>mode error</source>
        <translation>Betriebsartfehler</translation>
    </message>
    <message>
        <source>the amplifier refuses the command in its current mode</source>
        <translation>der Verstärker lehnt den Befehl in seiner aktuellen Betriebsart ab</translation>
    </message>
    <message>
        <source>put it back into measuring mode (leave the setting menu on the amplifier)</source>
        <translation>schalten Sie ihn zurück in den Messbetrieb (Einstellmenü am Verstärker verlassen)</translation>
    </message>
    <message>
        <source>ID number error</source>
        <translation>ID-Nummernfehler</translation>
    </message>
    <message>
        <source>the ID in the command names no connected amplifier</source>
        <translation>die ID im Befehl nennt keinen angeschlossenen Verstärker</translation>
    </message>
    <message>
        <source>check the IDs on the amplifiers and the sensor ID configured in drillcal</source>
        <translation>prüfen Sie die IDs an den Verstärkern und die in drillcal eingestellte Sensor-ID</translation>
    </message>
    <message>
        <source>expansion line error</source>
        <translation>Erweiterungsleitungsfehler</translation>
    </message>
    <message>
        <source>the unit cannot reach the amplifiers over the expansion line</source>
        <translation>das Gerät erreicht die Verstärker über die Erweiterungsleitung nicht</translation>
    </message>
    <message>
        <source>check that the amplifiers are attached to the unit and are of a series it supports</source>
        <translation>prüfen Sie, dass die Verstärker am Gerät sitzen und zu einer unterstützten Baureihe gehören</translation>
    </message>
    <message>
        <source>write control error</source>
        <translation>Schreibsteuerungsfehler</translation>
    </message>
    <message>
        <source>the unit is not in a writable state</source>
        <translation>das Gerät ist nicht beschreibbar</translation>
    </message>
    <message>
        <source>set the unit&apos;s read/write switch to R/W before writing settings</source>
        <translation>stellen Sie den Lese/Schreib-Schalter des Geräts vor dem Schreiben von Einstellungen auf R/W</translation>
    </message>
    <message>
        <source>command format error</source>
        <translation>Befehlsformatfehler</translation>
    </message>
    <message>
        <source>the unit did not accept the command</source>
        <translation>das Gerät hat den Befehl nicht angenommen</translation>
    </message>
    <message>
        <source>check that the address belongs to a DL-EN1 and not to another device</source>
        <translation>prüfen Sie, dass die Adresse zu einem DL-EN1 gehört und nicht zu einem anderen Gerät</translation>
    </message>
    <message>
        <source>malformed KUKAVARPROXY reply (%s; received &apos;%s&apos;)</source>
        <translation>fehlerhafte KUKAVARPROXY-Antwort (%s; empfangen &apos;%s&apos;)</translation>
    </message>
    <message>
        <source>a KRL variable name is required</source>
        <translation>ein KRL-Variablenname ist erforderlich</translation>
    </message>
    <message>
        <source>the variable name and value are too long for one KUKAVARPROXY message (at most 65535 bytes)</source>
        <translation>Variablenname und Wert sind zu lang für eine KUKAVARPROXY-Nachricht (höchstens 65535 Bytes)</translation>
    </message>
    <message>
        <source>message id %u instead of %u</source>
        <translation>Nachrichtennummer %u statt %u</translation>
    </message>
    <message>
        <source>length field %zu is too small</source>
        <translation>Längenfeld %zu ist zu klein</translation>
    </message>
    <message>
        <source>function %d instead of %d</source>
        <translation>Funktion %d statt %d</translation>
    </message>
    <message>
        <source>value length %zu disagrees with message length %zu (with or without the 3-byte tail counted)</source>
        <translation>Wertlänge %zu passt nicht zur Nachrichtenlänge %zu (mit oder ohne den 3-Byte-Schluss gezählt)</translation>
    </message>
    <message>
        <source>reply tail %s instead of 00 01 01, 00 01 00 or 00 00 00</source>
        <translation>Antwortschluss %s statt 00 01 01, 00 01 00 oder 00 00 00</translation>
    </message>
    <message>
        <source>the KRL value &apos;%s&apos; could not be read: </source>
        <translation>der KRL-Wert &apos;%s&apos; konnte nicht gelesen werden: </translation>
    </message>
    <message>
        <source>the controller returned an empty value (the variable does not exist, is not declared GLOBAL, or its name is misspelt)</source>
        <translation>die Steuerung lieferte einen leeren Wert (die Variable existiert nicht, ist nicht GLOBAL deklariert oder ihr Name ist falsch geschrieben)</translation>
    </message>
    <message>
        <source>a structure must be written {...}</source>
        <translation>eine Struktur wird {...} geschrieben</translation>
    </message>
    <message>
        <source>the structure has no components</source>
        <translation>die Struktur hat keine Komponenten</translation>
    </message>
    <message>
        <source>expected a component name at position %zu</source>
        <translation>Komponentenname an Position %zu erwartet</translation>
    </message>
    <message>
        <source>component %s appears twice</source>
        <translation>die Komponente %s kommt zweimal vor</translation>
    </message>
    <message>
        <source>unbalanced braces or quotes</source>
        <translation>unausgeglichene Klammern oder Anführungszeichen</translation>
    </message>
    <message>
        <source>component %s has no value</source>
        <translation>die Komponente %s hat keinen Wert</translation>
    </message>
    <message>
        <source>expected &apos;,&apos; at position %zu</source>
        <translation>&apos;,&apos; an Position %zu erwartet</translation>
    </message>
    <message>
        <source>a &apos;,&apos; is followed by no component</source>
        <translation>auf ein &apos;,&apos; folgt keine Komponente</translation>
    </message>
    <message>
        <source>it is empty</source>
        <translation>er ist leer</translation>
    </message>
    <message>
        <source>it is not a number</source>
        <translation>er ist keine Zahl</translation>
    </message>
    <message>
        <source>the number is out of range</source>
        <translation>die Zahl liegt außerhalb des Wertebereichs</translation>
    </message>
    <message>
        <source>it is not a finite number</source>
        <translation>er ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>expected a FRAME, POS or E6POS value but the controller sent a %s value; check the variable name</source>
        <translation>ein FRAME-, POS- oder E6POS-Wert erwartet, aber die Steuerung sandte einen %s-Wert; prüfen Sie den Variablennamen</translation>
    </message>
    <message>
        <source>: component %s is not a finite number</source>
        <translation>: die Komponente %s ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>: component %s = %f is outside any robot&apos;s range</source>
        <translation>: die Komponente %s = %f liegt außerhalb des Bereichs jedes Roboters</translation>
    </message>
    <message>
        <source>expected an AXIS or E6AXIS value but the controller sent a %s value</source>
        <translation>ein AXIS- oder E6AXIS-Wert erwartet, aber die Steuerung sandte einen %s-Wert</translation>
    </message>
    <message>
        <source>the value read back differs from the value written: wrote %s, the controller holds %s</source>
        <translation>der zurückgelesene Wert weicht vom geschriebenen ab: geschrieben %s, die Steuerung hält %s</translation>
    </message>
    <message>
        <source>the value read back differs from the value written in component %s: wrote %s, the controller holds %s</source>
        <translation>der zurückgelesene Wert weicht in der Komponente %s vom geschriebenen ab: geschrieben %s, die Steuerung hält %s</translation>
    </message>
    <message>
        <source>the value read back has no component %s although it was written</source>
        <translation>der zurückgelesene Wert hat keine Komponente %s, obwohl sie geschrieben wurde</translation>
    </message>
    <message>
        <source>the controller returned an empty value when the variable was read back (it does not exist or is not declared GLOBAL)</source>
        <translation>die Steuerung lieferte beim Rücklesen der Variablen einen leeren Wert (sie existiert nicht oder ist nicht GLOBAL deklariert)</translation>
    </message>
    <message>
        <source>the camera refused the user name (it asked for the user name again instead of the password); check the user name (factory default: admin)</source>
        <translation>die Kamera hat den Benutzernamen abgelehnt (sie fragte erneut nach dem Benutzernamen statt nach dem Passwort); prüfen Sie den Benutzernamen (Werkseinstellung: admin)</translation>
    </message>
    <message>
        <source>the camera sent binary bytes instead of the &apos;%s&apos; prompt</source>
        <translation>die Kamera sandte Binärbytes statt der Eingabeaufforderung &apos;%s&apos;</translation>
    </message>
    <message>
        <source>the camera sent %zu lines but no &apos;%s&apos; prompt</source>
        <translation>die Kamera sandte %zu Zeilen, aber keine Eingabeaufforderung &apos;%s&apos;</translation>
    </message>
    <message>
        <source>the camera did not send the &apos;%s&apos; prompt</source>
        <translation>die Kamera sandte die Eingabeaufforderung &apos;%s&apos; nicht</translation>
    </message>
    <message>
        <source>the answer to the login is not text</source>
        <translation>die Antwort auf die Anmeldung ist kein Text</translation>
    </message>
    <message>
        <source>the camera refused the login (it asked for the user name again); check the user name and password (factory default: admin, empty password)</source>
        <translation>die Kamera hat die Anmeldung abgelehnt (sie fragte erneut nach dem Benutzernamen); prüfen Sie Benutzername und Passwort (Werkseinstellung: admin, leeres Passwort)</translation>
    </message>
    <message>
        <source>no answer to the login</source>
        <translation>keine Antwort auf die Anmeldung</translation>
    </message>
    <message>
        <source>the camera refused the login (&apos;%s&apos;); check the user name and password (factory default: admin, empty password)</source>
        <translation>die Kamera hat die Anmeldung abgelehnt (&apos;%s&apos;); prüfen Sie Benutzername und Passwort (Werkseinstellung: admin, leeres Passwort)</translation>
    </message>
    <message>
        <source>the reply to %s is not a status line</source>
        <translation>die Antwort auf %s ist keine Statuszeile</translation>
    </message>
    <message>
        <source>the status line is too long</source>
        <translation>die Statuszeile ist zu lang</translation>
    </message>
</context>
<context>
    <name>drillcal::quality</name>
    <message>
        <source>&apos;%s&apos; cannot be written</source>
        <translation>&apos;%s&apos; kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>&apos;%s&apos; cannot be written (disk full?)</source>
        <translation>&apos;%s&apos; kann nicht geschrieben werden (Datenträger voll?)</translation>
    </message>
    <message>
        <source>&apos;%s&apos; cannot be written: </source>
        <translation>&apos;%s&apos; kann nicht geschrieben werden: </translation>
    </message>
</context>
<context>
    <name>drillcal::robot_export</name>
    <message>
        <source>no zones to export</source>
        <translation>keine Zonen zum Exportieren</translation>
    </message>
    <message>
        <source>a zone to export has no name</source>
        <translation>eine zu exportierende Zone hat keinen Namen</translation>
    </message>
    <message>
        <source>two zones to export are named &apos;%s&apos;</source>
        <translation>zwei zu exportierende Zonen heißen &apos;%s&apos;</translation>
    </message>
    <message>
        <source>zone &apos;%s&apos;: </source>
        <translation>Zone &apos;%s&apos;: </translation>
    </message>
    <message>
        <source>zones &apos;%s&apos; and &apos;%s&apos; are both base %d: one frame would overwrite the other in the robot</source>
        <translation>die Zonen &apos;%s&apos; und &apos;%s&apos; sind beide Basis %d: ein Koordinatensystem würde das andere im Roboter überschreiben</translation>
    </message>
    <message>
        <source>zones &apos;%s&apos; and &apos;%s&apos; both use PR[%d]</source>
        <translation>die Zonen &apos;%s&apos; und &apos;%s&apos; verwenden beide PR[%d]</translation>
    </message>
    <message>
        <source>two zones would declare wobjdata &apos;%s&apos;: give each zone its own name</source>
        <translation>zwei Zonen würden wobjdata &apos;%s&apos; deklarieren: geben Sie jeder Zone einen eigenen Namen</translation>
    </message>
    <message>
        <source>zone &apos;%s&apos;: its %s text does not read back: </source>
        <translation>Zone &apos;%s&apos;: ihr %s-Text lässt sich nicht zurücklesen: </translation>
    </message>
    <message>
        <source>zone &apos;%s&apos;: its %s text reads back as base %d, %s mm and %s deg off the frame written</source>
        <translation>Zone &apos;%s&apos;: ihr %s-Text wird als Basis %d zurückgelesen, %s mm und %s deg vom geschriebenen Koordinatensystem entfernt</translation>
    </message>
    <message>
        <source>zone &apos;%s&apos; (BASE_DATA[%d]): </source>
        <translation>Zone &apos;%s&apos; (BASE_DATA[%d]): </translation>
    </message>
    <message>
        <source>no zone&apos;s base was written</source>
        <translation>keine Basis einer Zone wurde geschrieben</translation>
    </message>
    <message>
        <source>the bases of %s were written before</source>
        <translation>die Basen von %s wurden zuvor geschrieben</translation>
    </message>
    <message>
        <source>plausibility gate: </source>
        <translation>Plausibilitätsprüfung: </translation>
    </message>
    <message>
        <source>not written: %s could not be read from %s before the write (</source>
        <translation>nicht geschrieben: %s konnte vor dem Schreiben nicht von %s gelesen werden (</translation>
    </message>
    <message>
        <source>not written: the operator cancelled the write of %s</source>
        <translation>nicht geschrieben: der Bediener hat das Schreiben von %s abgebrochen</translation>
    </message>
    <message>
        <source>the controller still holds %s</source>
        <translation>die Steuerung enthält weiterhin %s</translation>
    </message>
    <message>
        <source>not written: the audit log could not be written (</source>
        <translation>nicht geschrieben: das Audit-Protokoll konnte nicht geschrieben werden (</translation>
    </message>
    <message>
        <source>writing BASE_DATA[%d] to %s failed: </source>
        <translation>Schreiben von BASE_DATA[%d] auf %s fehlgeschlagen: </translation>
    </message>
    <message>
        <source>the controller may hold the old or the new value, read it before running the program</source>
        <translation>die Steuerung kann den alten oder den neuen Wert enthalten; lesen Sie ihn, bevor Sie das Programm starten</translation>
    </message>
    <message>
        <source>%s on %s reads back %s, not the value written (%s mm, %s deg apart)</source>
        <translation>%s auf %s wird als %s zurückgelesen, nicht als der geschriebene Wert (%s mm, %s deg Abweichung)</translation>
    </message>
    <message>
        <source>do not run the program until it is corrected</source>
        <translation>starten Sie das Programm erst, wenn dies korrigiert ist</translation>
    </message>
    <message>
        <source>%s was written and verified, but the audit log could not record it: </source>
        <translation>%s wurde geschrieben und geprüft, aber das Audit-Protokoll konnte es nicht aufzeichnen: </translation>
    </message>
    <message>
        <source>the correction frame has non-finite values</source>
        <translation>das Korrektur-Koordinatensystem hat nicht endliche Werte</translation>
    </message>
    <message>
        <source>the correction translation of %s mm exceeds the plausibility limit of %s mm</source>
        <translation>die Korrekturverschiebung von %s mm überschreitet die Plausibilitätsgrenze von %s mm</translation>
    </message>
    <message>
        <source>the correction displacement at %s of %s mm exceeds the plausibility limit of %s mm</source>
        <translation>die Korrekturverschiebung an %s von %s mm überschreitet die Plausibilitätsgrenze von %s mm</translation>
    </message>
    <message>
        <source>refused: </source>
        <translation>abgelehnt: </translation>
    </message>
    <message>
        <source>an override needs both the engineer&apos;s name and a reason</source>
        <translation>eine Übersteuerung braucht den Namen des Ingenieurs und eine Begründung</translation>
    </message>
    <message>
        <source>cannot be overridden</source>
        <translation>nicht übersteuerbar</translation>
    </message>
    <message>
        <source>refused: an override must be recorded in an audit log, and none is available</source>
        <translation>abgelehnt: eine Übersteuerung muss in einem Audit-Protokoll aufgezeichnet werden, und keines ist verfügbar</translation>
    </message>
    <message>
        <source>refused: the override could not be recorded (</source>
        <translation>abgelehnt: die Übersteuerung konnte nicht aufgezeichnet werden (</translation>
    </message>
    <message>
        <source>the correction translation of %s mm exceeds the plausibility limit of %s mm (a wrong hole, wrong nominal data or a wrong base is more likely than a real offset; check the measurement, or have an engineer override)</source>
        <translation>die Korrekturverschiebung von %s mm überschreitet die Plausibilitätsgrenze von %s mm (eine falsche Bohrung, falsche Solldaten oder eine falsche Basis sind wahrscheinlicher als ein echter Versatz; prüfen Sie die Messung oder lassen Sie einen Ingenieur übersteuern)</translation>
    </message>
    <message>
        <source>the correction displacement at %s of %s mm exceeds the plausibility limit of %s mm (a wrong hole, wrong nominal data or a wrong base is more likely than a real offset; check the measurement, or have an engineer override)</source>
        <translation>die Korrekturverschiebung an %s von %s mm überschreitet die Plausibilitätsgrenze von %s mm (eine falsche Bohrung, falsche Solldaten oder eine falsche Basis sind wahrscheinlicher als ein echter Versatz; prüfen Sie die Messung oder lassen Sie einen Ingenieur übersteuern)</translation>
    </message>
    <message>
        <source>the correction rotation of %s deg exceeds the plausibility limit of %s deg (a wrong hole, wrong nominal data or a wrong base is more likely than a real offset; check the measurement, or have an engineer override)</source>
        <translation>die Korrekturdrehung von %s deg überschreitet die Plausibilitätsgrenze von %s deg (eine falsche Bohrung, falsche Solldaten oder eine falsche Basis sind wahrscheinlicher als ein echter Versatz; prüfen Sie die Messung oder lassen Sie einen Ingenieur übersteuern)</translation>
    </message>
    <message>
        <source>the plausibility gate was overridden by engineer %s: </source>
        <translation>die Plausibilitätsprüfung wurde von Ingenieur %s übersteuert: </translation>
    </message>
</context>
<context>
    <name>drillcal::session</name>
    <message>
        <source>the session has no session record (damaged)</source>
        <translation>die Sitzung hat keinen Sitzungsdatensatz (beschädigt)</translation>
    </message>
    <message>
        <source>no migration from session schema v%d</source>
        <translation>keine Migration vom Sitzungsschema v%d</translation>
    </message>
    <message>
        <source>migrating session schema v%d to v%d failed (the original file is unchanged): </source>
        <translation>Migration des Sitzungsschemas v%d nach v%d fehlgeschlagen (die Originaldatei ist unverändert): </translation>
    </message>
    <message>
        <source>position calibration</source>
        <translation>Positionskalibrierung</translation>
    </message>
    <message>
        <source>Position calibration</source>
        <translation>Positionskalibrierung</translation>
    </message>
    <message>
        <source>direction calibration</source>
        <translation>Richtungskalibrierung</translation>
    </message>
    <message>
        <source>Direction calibration</source>
        <translation>Richtungskalibrierung</translation>
    </message>
    <message>
        <source>laser calibration</source>
        <translation>Laserkalibrierung</translation>
    </message>
    <message>
        <source>Laser calibration &amp; zero</source>
        <translation>Laser &amp; Nullabgleich</translation>
    </message>
    <message>
        <source>laser zero</source>
        <translation>Laser-Nullabgleich</translation>
    </message>
    <message>
        <source>base detection</source>
        <translation>Basiserkennung</translation>
    </message>
    <message>
        <source>Base detection</source>
        <translation>Basiserkennung</translation>
    </message>
    <message>
        <source>export</source>
        <translation>Export</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <source>complete: every planned step is completed</source>
        <translation>vollständig: jeder geplante Schritt ist abgeschlossen</translation>
    </message>
    <message>
        <source>resume at %s (%d measurement already taken in this step)</source>
        <translation>fortsetzen bei %s (%d Messung in diesem Schritt bereits erfasst)</translation>
    </message>
    <message>
        <source>resume at %s (%d measurements already taken in this step)</source>
        <translation>fortsetzen bei %s (%d Messungen in diesem Schritt bereits erfasst)</translation>
    </message>
    <message>
        <source>stored JSON of %s is not valid JSON</source>
        <translation>das gespeicherte JSON für %s ist kein gültiges JSON</translation>
    </message>
    <message>
        <source> has an unknown step &apos;%s&apos;</source>
        <translation>: unbekannter Schritt &apos;%s&apos;</translation>
    </message>
    <message>
        <source>unknown verdict &apos;%s&apos; (green, amber or red)</source>
        <translation>unbekannte Bewertung &apos;%s&apos; (green, amber oder red)</translation>
    </message>
    <message>
        <source>the device configuration</source>
        <translation>die Gerätekonfiguration</translation>
    </message>
    <message>
        <source>the planned steps</source>
        <translation>die geplanten Schritte</translation>
    </message>
    <message>
        <source>the planned steps are not a list</source>
        <translation>die geplanten Schritte sind keine Liste</translation>
    </message>
    <message>
        <source>a planned step is not a name</source>
        <translation>ein geplanter Schritt ist kein Name</translation>
    </message>
    <message>
        <source>measurement %lld</source>
        <translation>Messung %lld</translation>
    </message>
    <message>
        <source>no measurement with id %lld</source>
        <translation>keine Messung mit der Nummer %lld</translation>
    </message>
    <message>
        <source>result %lld</source>
        <translation>Ergebnis %lld</translation>
    </message>
    <message>
        <source>result %lld (options)</source>
        <translation>Ergebnis %lld (Optionen)</translation>
    </message>
    <message>
        <source>result %lld (summary)</source>
        <translation>Ergebnis %lld (Zusammenfassung)</translation>
    </message>
    <message>
        <source>result %lld (reasons)</source>
        <translation>Ergebnis %lld (Gründe)</translation>
    </message>
    <message>
        <source>audit entry %lld</source>
        <translation>Protokolleintrag %lld</translation>
    </message>
    <message>
        <source>step marker %lld</source>
        <translation>Schrittmarke %lld</translation>
    </message>
    <message>
        <source>integrity check could not run: </source>
        <translation>die Integritätsprüfung konnte nicht laufen: </translation>
    </message>
    <message>
        <source>integrity check: </source>
        <translation>Integritätsprüfung: </translation>
    </message>
    <message>
        <source>table &apos;%s&apos; is missing</source>
        <translation>die Tabelle &apos;%s&apos; fehlt</translation>
    </message>
    <message>
        <source>table &apos;%s&apos; row %s refers to a missing &apos;%s&apos; row</source>
        <translation>Tabelle &apos;%s&apos;, Zeile %s verweist auf eine fehlende Zeile in &apos;%s&apos;</translation>
    </message>
    <message>
        <source>the session record is missing</source>
        <translation>der Sitzungsdatensatz fehlt</translation>
    </message>
    <message>
        <source>cannot create a temporary folder to read &apos;%s&apos; without changing it</source>
        <translation>kann keinen temporären Ordner anlegen, um &apos;%s&apos; ohne Änderung zu lesen</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is an SQLite database but not a drillcal session (application id %s)</source>
        <translation>&apos;%s&apos; ist eine SQLite-Datenbank, aber keine drillcal-Sitzung (Anwendungskennung %s)</translation>
    </message>
    <message>
        <source>&apos;%s&apos; was written by a newer drillcal (session schema v%d); this build reads schema v%d to v%d. Open it with a newer drillcal; the file was not changed</source>
        <translation>&apos;%s&apos; wurde von einem neueren drillcal geschrieben (Sitzungsschema v%d); diese Version liest Schema v%d bis v%d. Öffnen Sie sie mit einem neueren drillcal; die Datei wurde nicht verändert</translation>
    </message>
    <message>
        <source>&apos;%s&apos; has the drillcal application id but no schema version (%d): damaged</source>
        <translation>&apos;%s&apos; hat die drillcal-Anwendungskennung, aber keine Schemaversion (%d): beschädigt</translation>
    </message>
    <message>
        <source>no such file: &apos;%s&apos;</source>
        <translation>Datei nicht gefunden: &apos;%s&apos;</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is not a regular file</source>
        <translation>&apos;%s&apos; ist keine reguläre Datei</translation>
    </message>
    <message>
        <source>cannot read the size of &apos;%s&apos;: </source>
        <translation>kann die Größe von &apos;%s&apos; nicht lesen: </translation>
    </message>
    <message>
        <source>&apos;%s&apos; is empty: not a drillcal session (or its creation was interrupted before anything was stored)</source>
        <translation>&apos;%s&apos; ist leer: keine drillcal-Sitzung (oder ihr Anlegen wurde abgebrochen, bevor etwas gespeichert war)</translation>
    </message>
    <message>
        <source>cannot open &apos;%s&apos; for reading</source>
        <translation>kann &apos;%s&apos; nicht zum Lesen öffnen</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is not a drillcal session (it is not an SQLite database file)</source>
        <translation>&apos;%s&apos; ist keine drillcal-Sitzung (keine SQLite-Datenbankdatei)</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is truncated: %lld bytes, shorter than the 100-byte database header</source>
        <translation>&apos;%s&apos; ist abgeschnitten: %lld Bytes, kürzer als der 100-Byte-Datenbankkopf</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is damaged: invalid page size in the header</source>
        <translation>&apos;%s&apos; ist beschädigt: ungültige Seitengröße im Kopf</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is truncated or damaged: %lld bytes, but its header describes %u pages of %u bytes; restore it from a backup</source>
        <translation>&apos;%s&apos; ist abgeschnitten oder beschädigt: %lld Bytes, aber ihr Kopf beschreibt %u Seiten zu %u Bytes; stellen Sie sie aus einer Sicherung wieder her</translation>
    </message>
    <message>
        <source>&apos;%s&apos; is damaged: </source>
        <translation>&apos;%s&apos; ist beschädigt: </translation>
    </message>
    <message>
        <source>&apos;%s&apos; is damaged (integrity check:%s) restore it from a backup</source>
        <translation>&apos;%s&apos; ist beschädigt (Integritätsprüfung:%s) stellen Sie sie aus einer Sicherung wieder her</translation>
    </message>
    <message>
        <source>cannot switch &apos;%s&apos; to WAL journaling (file system without shared memory support?)</source>
        <translation>kann &apos;%s&apos; nicht auf WAL-Journal umstellen (Dateisystem ohne Shared-Memory-Unterstützung?)</translation>
    </message>
</context>
<context>
    <name>drillcal::workflow</name>
    <message>
        <source>surface normal at %s: laser probe %d of %d, %.0f mm from the hole</source>
        <translation>Flächennormale an %s: Lasertastung %d von %d, %.0f mm von der Bohrung</translation>
    </message>
    <message>
        <source>surface normal at %s: </source>
        <translation>Flächennormale an %s: </translation>
    </message>
    <message>
        <source>datum hole %s: camera over its expected position</source>
        <translation>Bezugsbohrung %s: Kamera über der erwarteten Position</translation>
    </message>
    <message>
        <source>datum hole %s: search %.0f mm beside the expected position</source>
        <translation>Bezugsbohrung %s: Suche %.0f mm neben der erwarteten Position</translation>
    </message>
    <message>
        <source>datum hole %s was not found within %.0f mm of its expected position; check the part is loaded, the light, and the hole diameter (%.2f mm) in the cell configuration</source>
        <translation>Bezugsbohrung %s im Umkreis von %.0f mm um die erwartete Position nicht gefunden; prüfen Sie, ob das Werkstück geladen ist, die Beleuchtung und den Bohrungsdurchmesser (%.2f mm) in der Zellenkonfiguration</translation>
    </message>
    <message>
        <source>datum hole %s: </source>
        <translation>Bezugsbohrung %s: </translation>
    </message>
    <message>
        <source>datum hole %s: centre the camera on it (%.2f mm)</source>
        <translation>Bezugsbohrung %s: Kamera darauf zentrieren (%.2f mm)</translation>
    </message>
    <message>
        <source>datum hole %s was lost while centring the camera on it</source>
        <translation>Bezugsbohrung %s ging beim Zentrieren der Kamera verloren</translation>
    </message>
    <message>
        <source>datum hole %s: capture %d of %d, up to the clearance height for an independent approach</source>
        <translation>Bezugsbohrung %s: Aufnahme %d von %d, hoch auf die Freifahrhöhe für eine unabhängige Anfahrt</translation>
    </message>
    <message>
        <source>datum hole %s: capture %d of %d, down to the centred pose</source>
        <translation>Bezugsbohrung %s: Aufnahme %d von %d, hinunter zur zentrierten Pose</translation>
    </message>
    <message>
        <source>datum hole %s was not found again on capture %d of %d; check the light and that the part has not moved</source>
        <translation>Bezugsbohrung %s bei Aufnahme %d von %d nicht wiedergefunden; prüfen Sie die Beleuchtung und ob sich das Werkstück bewegt hat</translation>
    </message>
    <message>
        <source>capture %zu of %d from an independent approach, averaged with measurement %lld</source>
        <translation>Aufnahme %zu von %d aus unabhängiger Anfahrt, gemittelt mit Messung %lld</translation>
    </message>
    <message>
        <source>the typed-in hole_sigma_mm is used instead</source>
        <translation>stattdessen wird das eingegebene hole_sigma_mm verwendet</translation>
    </message>
    <message>
        <source>the head calibration carries no uncertainties (stored before the budget existed): the typed-in hole_sigma_mm = %.3g mm per axis is used instead</source>
        <translation>die Kopfkalibrierung enthält keine Unsicherheiten (vor dem Budget gespeichert): stattdessen wird das eingegebene hole_sigma_mm = %.3g mm je Achse verwendet</translation>
    </message>
    <message>
        <source>the head calibration carries no uncertainties: no plan can be predicted</source>
        <translation>die Kopfkalibrierung enthält keine Unsicherheiten: kein Plan vorhersagbar</translation>
    </message>
    <message>
        <source>the repeats per hole must be 1..%d</source>
        <translation>die Wiederholungen je Bohrung müssen 1..%d sein</translation>
    </message>
    <message>
        <source>the calibration plate was not recognised (%zu holes detected): </source>
        <translation>die Kalibrierplatte wurde nicht erkannt (%zu Bohrungen erkannt): </translation>
    </message>
    <message>
        <source>position calibration</source>
        <translation>Positionskalibrierung</translation>
    </message>
    <message>
        <source>in the uncertainty budget the spindle offset is uncertain by %.4f mm per axis (the image fit with the robot&apos;s repeatability and tilt at the plate pose)</source>
        <translation>im Unsicherheitsbudget ist der Spindelversatz um %.4f mm je Achse unsicher (Bildanpassung mit Wiederholgenauigkeit und Neigung des Roboters in der Plattenpose)</translation>
    </message>
    <message>
        <source>direction calibration, start pose</source>
        <translation>Richtungskalibrierung, Startpose</translation>
    </message>
    <message>
        <source>direction calibration: back to the start pose after move %d, before move %d</source>
        <translation>Richtungskalibrierung: zurück zur Startpose nach Bewegung %d, vor Bewegung %d</translation>
    </message>
    <message>
        <source>direction calibration, move %d: %.1f mm along head X, %.1f mm along head Y</source>
        <translation>Richtungskalibrierung, Bewegung %d: %.1f mm entlang Kopf-X, %.1f mm entlang Kopf-Y</translation>
    </message>
    <message>
        <source>after move %d</source>
        <translation>nach Bewegung %d</translation>
    </message>
    <message>
        <source>direction calibration, sighting: camera over the spindle hole (%.1f mm move)</source>
        <translation>Richtungskalibrierung, Anvisieren: Kamera über der Spindelbohrung (%.1f mm Fahrt)</translation>
    </message>
    <message>
        <source>spindle hole expected</source>
        <translation>Spindelbohrung erwartet</translation>
    </message>
    <message>
        <source>direction calibration: the spindle centre hole is not in the image after the sighting move; check the spindle-hole diameter in the cell configuration and the position calibration</source>
        <translation>Richtungskalibrierung: die Spindel-Mittenbohrung ist nach der Anvisierfahrt nicht im Bild; prüfen Sie den Spindelbohrungsdurchmesser in der Zellenkonfiguration und die Positionskalibrierung</translation>
    </message>
    <message>
        <source>the paper&apos;s short moves alone give %.4f +/- %.4f deg</source>
        <translation>die kurzen Bewegungen der Veröffentlichung allein ergeben %.4f +/- %.4f deg</translation>
    </message>
    <message>
        <source>laser calibration: %.0f mm above the safety height, room for the gauges</source>
        <translation>Laserkalibrierung: %.0f mm über der Sicherheitshöhe, Platz für die Endmaße</translation>
    </message>
    <message>
        <source>: up to the gauge height</source>
        <translation>: hoch auf Endmaßhöhe</translation>
    </message>
    <message>
        <source>: across at the gauge height</source>
        <translation>: quer in Endmaßhöhe</translation>
    </message>
    <message>
        <source>Remove every gauge block: the laser spot must fall on the bare plate.</source>
        <translation>Entfernen Sie alle Endmaße: der Laserpunkt muss auf die blanke Platte fallen.</translation>
    </message>
    <message>
        <source>Place the %.0f mm gauge block on the plate under the laser spot.</source>
        <translation>Legen Sie das %.0f-mm-Endmaß auf die Platte unter den Laserpunkt.</translation>
    </message>
    <message>
        <source>laser calibration, gauge %.0f mm: </source>
        <translation>Laserkalibrierung, Endmaß %.0f mm: </translation>
    </message>
    <message>
        <source>the laser reads %.3f mm, %.3f mm from its reading with the %.0f mm gauge; a %.0f mm difference in height must change it by about %.0f mm</source>
        <translation>der Laser misst %.3f mm, %.3f mm entfernt von seinem Messwert mit dem %.0f-mm-Endmaß; ein Höhenunterschied von %.0f mm muss ihn um etwa %.0f mm ändern</translation>
    </message>
    <message>
        <source>. Check that the gauge block lies flat under the laser spot and repeat the step.</source>
        <translation>. Prüfen Sie, ob das Endmaß flach unter dem Laserpunkt liegt, und wiederholen Sie den Schritt.</translation>
    </message>
    <message>
        <source>The gauge block does not seem to be under the laser spot: </source>
        <translation>Das Endmaß scheint nicht unter dem Laserpunkt zu liegen: </translation>
    </message>
    <message>
        <source>Remove the gauge block from the plate.</source>
        <translation>Entfernen Sie das Endmaß von der Platte.</translation>
    </message>
    <message>
        <source>laser zero</source>
        <translation>Laser-Nullabgleich</translation>
    </message>
    <message>
        <source>laser zero: </source>
        <translation>Laser-Nullabgleich: </translation>
    </message>
    <message>
        <source>its residual %.3f mm is %.1f times its predicted sigma (%.4f mm per axis), beyond the 3-sigma envelope (chance %.2g if it were measured as budgeted)</source>
        <translation>ihr Residuum %.3f mm ist das %.1f-fache ihres vorhergesagten sigma (%.4f mm je Achse), außerhalb der 3-sigma-Hülle (Wahrscheinlichkeit %.2g bei Messung wie budgetiert)</translation>
    </message>
    <message>
        <source>step 2 (direction calibration)</source>
        <translation>Schritt 2 (Richtungskalibrierung)</translation>
    </message>
    <message>
        <source>step 3 (laser calibration and zero)</source>
        <translation>Schritt 3 (Laserkalibrierung und Nullabgleich)</translation>
    </message>
    <message>
        <source>step 1 (position calibration, then step 2)</source>
        <translation>Schritt 1 (Positionskalibrierung, dann Schritt 2)</translation>
    </message>
    <message>
        <source>the head check of %s (&apos;%s&apos;) found </source>
        <translation>die Kopfprüfung vom %s (&apos;%s&apos;) ergab </translation>
    </message>
    <message>
        <source>; and the head check of %s (&apos;%s&apos;) found </source>
        <translation>; und die Kopfprüfung vom %s (&apos;%s&apos;) ergab </translation>
    </message>
    <message>
        <source>Base detection is refused: the measuring head has drifted since the calibration in use: </source>
        <translation>Basiserkennung abgelehnt: der Messkopf ist seit der verwendeten Kalibrierung gedriftet: </translation>
    </message>
    <message>
        <source>. Recalibrate the head (%s) and run base detection again; an engineer may override with name and reason (audited).</source>
        <translation>. Kalibrieren Sie den Kopf neu (%s) und führen Sie die Basiserkennung erneut durch; ein Ingenieur kann mit Name und Begründung übersteuern (protokolliert).</translation>
    </message>
    <message>
        <source>base detection: the head-check gate cannot read this session&apos;s file: </source>
        <translation>Basiserkennung: die Kopfprüfungssperre kann die Datei dieser Sitzung nicht lesen: </translation>
    </message>
    <message>
        <source>base detection: the head-check gate cannot read this session&apos;s cell: </source>
        <translation>Basiserkennung: die Kopfprüfungssperre kann die Zelle dieser Sitzung nicht lesen: </translation>
    </message>
    <message>
        <source>base detection: the head checks of cell &quot;%s&quot; cannot be listed: </source>
        <translation>Basiserkennung: die Kopfprüfungen der Zelle &quot;%s&quot; können nicht aufgelistet werden: </translation>
    </message>
    <message>
        <source>an override of the head-check gate needs the engineer&apos;s name and a reason (both are written to the audit log): </source>
        <translation>eine Übersteuerung der Kopfprüfungssperre braucht den Namen des Ingenieurs und eine Begründung (beides wird ins Audit-Protokoll geschrieben): </translation>
    </message>
    <message>
        <source>the override could not be audited, so base detection is refused: </source>
        <translation>die Übersteuerung konnte nicht protokolliert werden, daher wird die Basiserkennung abgelehnt: </translation>
    </message>
    <message>
        <source>: not judged, a value or sigma is not a finite number</source>
        <translation>: nicht bewertet, ein Wert oder sigma ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>: not judged, the calibration in use carries no uncertainty for it (stored before the uncertainty budget): no limit can be derived</source>
        <translation>: nicht bewertet, die verwendete Kalibrierung enthält dafür keine Unsicherheit (vor dem Unsicherheitsbudget gespeichert): keine Grenze ableitbar</translation>
    </message>
    <message>
        <source>: not judged, the check&apos;s own uncertainty of it is not known</source>
        <translation>: nicht bewertet, die eigene Unsicherheit der Prüfung dafür ist nicht bekannt</translation>
    </message>
    <message>
        <source>: DRIFT, changed by %s %s (calibrated %s, now %s), beyond its limit %s %s = %.2f x sqrt(%s^2 + %s^2) (the calibration&apos;s and the check&apos;s sigma)</source>
        <translation>: DRIFT, geändert um %s %s (kalibriert %s, jetzt %s), jenseits der Grenze %s %s = %.2f x sqrt(%s^2 + %s^2) (sigma der Kalibrierung und der Prüfung)</translation>
    </message>
    <message>
        <source>: within, changed by %s %s (calibrated %s, now %s), inside its limit %s %s = %.2f x sqrt(%s^2 + %s^2) (the calibration&apos;s and the check&apos;s sigma)</source>
        <translation>: innerhalb, geändert um %s %s (kalibriert %s, jetzt %s), innerhalb der Grenze %s %s = %.2f x sqrt(%s^2 + %s^2) (sigma der Kalibrierung und der Prüfung)</translation>
    </message>
    <message>
        <source>pixel scale</source>
        <translation>Pixelmaßstab</translation>
    </message>
    <message>
        <source>spindle offset (radial, visual frame)</source>
        <translation>Spindelversatz (radial, Bildkoordinaten)</translation>
    </message>
    <message>
        <source> (moved by %+.4f, %+.4f mm in visual x, y)</source>
        <translation> (verschoben um %+.4f, %+.4f mm in Bild-x, -y)</translation>
    </message>
    <message>
        <source>camera rotation (from the plate&apos;s rotation in the view)</source>
        <translation>Kameradrehung (aus der Drehung der Platte im Bild)</translation>
    </message>
    <message>
        <source>laser zero s_z0</source>
        <translation>Laser-Nullabgleich s_z0</translation>
    </message>
    <message>
        <source>head check: all %d quantities within their limits</source>
        <translation>Kopfprüfung: alle %d Größen innerhalb ihrer Grenzen</translation>
    </message>
    <message>
        <source>the paper&apos;s fixed limit (the cell declares no robot_repeatability_mm)</source>
        <translation>feste Grenze aus der Veröffentlichung (die Zelle gibt kein robot_repeatability_mm an)</translation>
    </message>
    <message>
        <source>from the declared robot repeatability RP %.3f mm</source>
        <translation>aus der angegebenen Wiederholgenauigkeit des Roboters RP %.3f mm</translation>
    </message>
    <message>
        <source>only %zu of %zu plate holes were identified: clean the plate and check the light</source>
        <translation>nur %zu von %zu Plattenbohrungen wurden erkannt: reinigen Sie die Platte und prüfen Sie die Beleuchtung</translation>
    </message>
    <message>
        <source>%zu of %zu plate holes identified (missing: %s)</source>
        <translation>%zu von %zu Plattenbohrungen erkannt (fehlt: %s)</translation>
    </message>
    <message>
        <source>plate holes deviate from the plate drawing by %.4f mm rms (limit 0.02 mm): wrong plate or dirt in a hole</source>
        <translation>die Plattenbohrungen weichen um %.4f mm rms von der Plattenzeichnung ab (Grenze 0.02 mm): falsche Platte oder Schmutz in einer Bohrung</translation>
    </message>
    <message>
        <source>plate holes deviate from the drawing by %.4f mm rms (above the 0.01 mm plate tolerance)</source>
        <translation>die Plattenbohrungen weichen um %.4f mm rms von der Zeichnung ab (über der Plattentoleranz von 0.01 mm)</translation>
    </message>
    <message>
        <source>the pixel scale is uncertain by %.3f%% (limit 0.1%%)</source>
        <translation>der Pixelmaßstab ist um %.3f%% unsicher (Grenze 0.1%%)</translation>
    </message>
    <message>
        <source>the pixel scale is uncertain by %.3f%%</source>
        <translation>der Pixelmaßstab ist um %.3f%% unsicher</translation>
    </message>
    <message>
        <source>the spindle position is uncertain by %.3f mm (limit 0.05 mm)</source>
        <translation>die Spindelposition ist um %.3f mm unsicher (Grenze 0.05 mm)</translation>
    </message>
    <message>
        <source>the spindle position is uncertain by %.3f mm</source>
        <translation>die Spindelposition ist um %.3f mm unsicher</translation>
    </message>
    <message>
        <source>all %zu plate holes identified; scale %.3f px/mm, spindle at (%.3f, %.3f) mm +/- %.4f mm from the image fit</source>
        <translation>alle %zu Plattenbohrungen erkannt; Maßstab %.3f px/mm, Spindel bei (%.3f, %.3f) mm +/- %.4f mm aus der Bildanpassung</translation>
    </message>
    <message>
        <source> (the robot&apos;s declared repeatability alone gives %.4f deg)</source>
        <translation> (die angegebene Wiederholgenauigkeit des Roboters allein ergibt %.4f deg)</translation>
    </message>
    <message>
        <source>the camera rotation is uncertain by %.3f deg (limit %.3f deg)</source>
        <translation>die Kameradrehung ist um %.3f deg unsicher (Grenze %.3f deg)</translation>
    </message>
    <message>
        <source>use longer moves or the spindle-hole sighting</source>
        <translation>verwenden Sie längere Bewegungen oder das Anvisieren der Spindelbohrung</translation>
    </message>
    <message>
        <source>the camera rotation is uncertain by %.3f deg (amber above %.3f deg)</source>
        <translation>die Kameradrehung ist um %.3f deg unsicher (gelb über %.3f deg)</translation>
    </message>
    <message>
        <source>image displacements are %.2f%% off the robot moves: the pixel scale or the plate definition is wrong</source>
        <translation>die Bildverschiebungen weichen um %.2f%% von den Roboterbewegungen ab: der Pixelmaßstab oder die Plattendefinition ist falsch</translation>
    </message>
    <message>
        <source>image displacements are %.2f%% off the robot moves</source>
        <translation>die Bildverschiebungen weichen um %.2f%% von den Roboterbewegungen ab</translation>
    </message>
    <message>
        <source>a hole moved %.3f mm more or less than the robot (limit %.3f mm, %s): the robot scatters more than declared, or a hole was mis-detected</source>
        <translation>eine Bohrung bewegte sich %.3f mm mehr oder weniger als der Roboter (Grenze %.3f mm, %s): der Roboter streut stärker als angegeben, oder eine Bohrung wurde falsch erkannt</translation>
    </message>
    <message>
        <source>a hole moved %.3f mm more or less than the robot (amber above %.3f mm, %s)</source>
        <translation>eine Bohrung bewegte sich %.3f mm mehr oder weniger als der Roboter (gelb über %.3f mm, %s)</translation>
    </message>
    <message>
        <source>without the spindle-hole sighting the angle rests on short moves only</source>
        <translation>ohne Anvisieren der Spindelbohrung beruht der Winkel nur auf kurzen Bewegungen</translation>
    </message>
    <message>
        <source>camera rotation %.4f +/- %.4f deg; moves match the image to %.2f%%</source>
        <translation>Kameradrehung %.4f +/- %.4f deg; Bewegungen stimmen auf %.2f%% mit dem Bild überein</translation>
    </message>
    <message>
        <source>laser readings scatter %.3f mm around the fitted line (limit 0.05 mm): check the gauge blocks and the spot</source>
        <translation>die Lasermesswerte streuen %.3f mm um die Ausgleichsgerade (Grenze 0.05 mm): prüfen Sie die Endmaße und den Laserpunkt</translation>
    </message>
    <message>
        <source>laser readings scatter %.3f mm around the fitted line</source>
        <translation>die Lasermesswerte streuen %.3f mm um die Ausgleichsgerade</translation>
    </message>
    <message>
        <source>a beam angle of %.1f deg is implausibly flat for this mounting</source>
        <translation>ein Strahlwinkel von %.1f deg ist für diese Montage unplausibel flach</translation>
    </message>
    <message>
        <source>only two gauge heights: the fit cannot be checked</source>
        <translation>nur zwei Endmaßhöhen: die Anpassung kann nicht geprüft werden</translation>
    </message>
    <message>
        <source>beam angle %.3f +/- %.3f deg from %zu gauges, residual %.4f mm rms</source>
        <translation>Strahlwinkel %.3f +/- %.3f deg aus %zu Endmaßen, Residuum %.4f mm rms</translation>
    </message>
    <message>
        <source>the laser readings at the safety height scatter %.3f mm (limit %.3f mm, %s): the robot or the part is moving, or the spot is on a bad surface</source>
        <translation>die Lasermesswerte in Sicherheitshöhe streuen %.3f mm (Grenze %.3f mm, %s): der Roboter oder das Werkstück bewegt sich, oder der Laserpunkt liegt auf einer schlechten Oberfläche</translation>
    </message>
    <message>
        <source>the laser readings at the safety height scatter %.3f mm (amber above %.3f mm, %s)</source>
        <translation>die Lasermesswerte in Sicherheitshöhe streuen %.3f mm (gelb über %.3f mm, %s)</translation>
    </message>
    <message>
        <source>s_z0 = %.4f mm +/- %.4f mm from %d readings</source>
        <translation>s_z0 = %.4f mm +/- %.4f mm aus %d Messwerten</translation>
    </message>
    <message>
        <source>%s has %d %s, the %s method needs at least %d: add datum holes to the zone or choose another method</source>
        <translation>%s hat %d %s, das Verfahren %s braucht mindestens %d: fügen Sie der Zone Bezugsbohrungen hinzu oder wählen Sie ein anderes Verfahren</translation>
    </message>
    <message>
        <source>fit holes</source>
        <translation>Ausgleichsbohrungen</translation>
    </message>
    <message>
        <source>datum holes</source>
        <translation>Bezugsbohrungen</translation>
    </message>
    <message>
        <source>program hole %d does not exist: program_holes has %d entries (0..%d)</source>
        <translation>Programmbohrung %d existiert nicht: program_holes hat %d Einträge (0..%d)</translation>
    </message>
    <message>
        <source>program hole %d is listed twice in this zone</source>
        <translation>Programmbohrung %d ist in dieser Zone doppelt aufgeführt</translation>
    </message>
    <message>
        <source>program hole %d is already in %s: a program hole is drilled in one zone&apos;s frame</source>
        <translation>Programmbohrung %d ist bereits in %s: eine Programmbohrung wird im Koordinatensystem einer einzigen Zone gebohrt</translation>
    </message>
    <message>
        <source>is %.1f mm from the zone&apos;s datum hole &apos;%s&apos;, more than %.0f mm: the zone&apos;s base lies on the part near its holes; check the units (mm) and that it is in robot base coordinates</source>
        <translation>ist %.1f mm von der Bezugsbohrung &apos;%s&apos; der Zone entfernt, mehr als %.0f mm: die Basis der Zone liegt auf dem Werkstück nahe ihren Bohrungen; prüfen Sie die Einheiten (mm) und dass sie in Roboter-Basiskoordinaten angegeben ist</translation>
    </message>
    <message>
        <source>program hole %d is in no zone: with zones, every program hole is drilled in one zone&apos;s frame (add it to a zone&apos;s program_holes)</source>
        <translation>Programmbohrung %d ist in keiner Zone: mit Zonen wird jede Programmbohrung im Koordinatensystem einer Zone gebohrt (fügen Sie sie den program_holes einer Zone hinzu)</translation>
    </message>
    <message>
        <source>there is no zone %zu: the cell configuration has %zu</source>
        <translation>es gibt keine Zone %zu: die Zellenkonfiguration hat %zu</translation>
    </message>
    <message>
        <source>GREEN</source>
        <translation>GRÜN</translation>
    </message>
    <message>
        <source>AMBER</source>
        <translation>GELB</translation>
    </message>
    <message>
        <source>RED</source>
        <translation>ROT</translation>
    </message>
    <message>
        <source>two-hole</source>
        <translation>Zweiloch</translation>
    </message>
    <message>
        <source>three-hole</source>
        <translation>Dreiloch</translation>
    </message>
    <message>
        <source>must be at least 64 px, is %.6g</source>
        <translation>muss mindestens 64 px sein, ist %.6g</translation>
    </message>
    <message>
        <source>must be positive, is %.6g</source>
        <translation>muss positiv sein, ist %.6g</translation>
    </message>
    <message>
        <source>must be &gt;= 0 (0: telecentric lens), is %.6g</source>
        <translation>muss &gt;= 0 sein (0: telezentrisches Objektiv), ist %.6g</translation>
    </message>
    <message>
        <source>direction calibration needs at least one move</source>
        <translation>die Richtungskalibrierung braucht mindestens eine Fahrt</translation>
    </message>
    <message>
        <source>every move must be at least 0.5 mm long</source>
        <translation>jede Fahrt muss mindestens 0.5 mm lang sein</translation>
    </message>
    <message>
        <source>must be above 0.2 mm, is %.6g</source>
        <translation>muss über 0.2 mm liegen, ist %.6g</translation>
    </message>
    <message>
        <source>laser calibration needs at least two gauge heights</source>
        <translation>die Laserkalibrierung braucht mindestens zwei Endmaßhöhen</translation>
    </message>
    <message>
        <source>a gauge height must be &gt;= 0 and below laser_calibration_lift_mm (%.6g mm), is %.6g</source>
        <translation>eine Endmaßhöhe muss &gt;= 0 und unter laser_calibration_lift_mm (%.6g mm) liegen, ist %.6g</translation>
    </message>
    <message>
        <source>must be 1..1000, is %.6g</source>
        <translation>muss 1..1000 sein, ist %.6g</translation>
    </message>
    <message>
        <source>must be 1..32 (KUKA BASE_DATA[1..32]), is %.6g</source>
        <translation>muss 1..32 sein (KUKA BASE_DATA[1..32]), ist %.6g</translation>
    </message>
    <message>
        <source>the workpiece needs at least two datum holes, has %.6g</source>
        <translation>das Werkstück braucht mindestens zwei Bezugsbohrungen, hat %.6g</translation>
    </message>
    <message>
        <source>a datum hole needs an id (&quot;P1&quot;, ...)</source>
        <translation>eine Bezugsbohrung braucht eine Kennung (&quot;P1&quot;, ...)</translation>
    </message>
    <message>
        <source>the id &apos;%s&apos; is already used by datum_holes[%zu]: every datum hole needs its own id</source>
        <translation>die Kennung &apos;%s&apos; ist schon von datum_holes[%zu] belegt: jede Bezugsbohrung braucht ihre eigene Kennung</translation>
    </message>
    <message>
        <source>datum hole &apos;%s&apos; needs a unit normal, |n| = %.6g (divide by the length)</source>
        <translation>die Bezugsbohrung &apos;%s&apos; braucht eine Einheitsnormale, |n| = %.6g (durch die Länge teilen)</translation>
    </message>
    <message>
        <source>the first datum hole needs its nominal surface normal (unit vector into the part, robot base; the two-hole method and the normal probe use it)</source>
        <translation>die erste Bezugsbohrung braucht ihre Soll-Flächennormale (Einheitsvektor ins Teil, Roboterbasis; Zweilochverfahren und Normalenantastung verwenden sie)</translation>
    </message>
    <message>
        <source>must be 0..10, is %.6g</source>
        <translation>muss 0..10 sein, ist %.6g</translation>
    </message>
    <message>
        <source>must be &gt;= 0, is %.6g</source>
        <translation>muss &gt;= 0 sein, ist %.6g</translation>
    </message>
    <message>
        <source>must be 1..%.6g, is %.6g</source>
        <translation>muss 1..%.6g sein, ist %.6g</translation>
    </message>
    <message>
        <source>must be a positive number of mm, is %.6g</source>
        <translation>muss eine positive Zahl in mm sein, ist %.6g</translation>
    </message>
    <message>
        <source>must be above 1 mm, is %.6g</source>
        <translation>muss über 1 mm liegen, ist %.6g</translation>
    </message>
    <message>
        <source>must be 0..5 mm (ISO 9283 RP from the robot&apos;s datasheet), is %.6g</source>
        <translation>muss 0..5 mm sein (ISO 9283 RP aus dem Datenblatt des Roboters), ist %.6g</translation>
    </message>
    <message>
        <source>must be 0..1 deg, is %.6g</source>
        <translation>muss 0..1 deg sein, ist %.6g</translation>
    </message>
    <message>
        <source>must be 0..1 deg (1 sigma, from a laser-tracker survey), is %.6g</source>
        <translation>muss 0..1 deg sein (1 sigma, aus einer Lasertracker-Vermessung), ist %.6g</translation>
    </message>
    <message>
        <source>must be 0..10 mm per m (1 sigma, from a laser-tracker survey), is %.6g</source>
        <translation>muss 0..10 mm pro m sein (1 sigma, aus einer Lasertracker-Vermessung), ist %.6g</translation>
    </message>
    <message>
        <source>must be 0..5 mm (the drawing&apos;s position tolerance, +/-), is %.6g</source>
        <translation>muss 0..5 mm sein (die Positionstoleranz der Zeichnung, +/-), ist %.6g</translation>
    </message>
    <message>
        <source>must be 0..5 mm (the part&apos;s form deviation from a rigid body, +/-), is %.6g</source>
        <translation>muss 0..5 mm sein (die Formabweichung des Teils von einem starren Körper, +/-), ist %.6g</translation>
    </message>
    <message>
        <source>must be -40..60 K (the part&apos;s temperature minus 20 degC), is %.6g</source>
        <translation>muss -40..60 K sein (die Temperatur des Teils minus 20 °C), ist %.6g</translation>
    </message>
    <message>
        <source>must be 0..1e-4 per K (aluminium 23e-6, steel 12e-6, CFRP about 2e-6), is %.6g</source>
        <translation>muss 0..1e-4 pro K sein (Aluminium 23e-6, Stahl 12e-6, CFK etwa 2e-6), ist %.6g</translation>
    </message>
    <message>
        <source>%s of the upper corner (%.6g mm) must be above the lower corner&apos;s (workspace_min_mm[%d] = %.6g mm)</source>
        <translation>%s der oberen Ecke (%.6g mm) muss über dem der unteren Ecke liegen (workspace_min_mm[%d] = %.6g mm)</translation>
    </message>
    <message>
        <source>is %.6g mm, more than %.6g mm: </source>
        <translation>ist %.6g mm, mehr als %.6g mm: </translation>
    </message>
    <message>
        <source>is %.6g deg, outside %.6g..%.6g deg: </source>
        <translation>ist %.6g deg, außerhalb %.6g..%.6g deg: </translation>
    </message>
    <message>
        <source>is %.6g mm, outside %.6g..%.6g mm: </source>
        <translation>ist %.6g mm, außerhalb %.6g..%.6g mm: </translation>
    </message>
    <message>
        <source>%s = %.6g mm of </source>
        <translation>%s = %.6g mm: </translation>
    </message>
    <message>
        <source> is below the workspace box (workspace_min_mm[%d] = %.6g mm): check the value (mm, robot base coordinates) or the box</source>
        <translation> liegt unter dem Arbeitsraum (workspace_min_mm[%d] = %.6g mm): prüfen Sie den Wert (mm, Roboterbasis-Koordinaten) oder den Arbeitsraum</translation>
    </message>
    <message>
        <source> is above the workspace box (workspace_max_mm[%d] = %.6g mm): check the value (mm, robot base coordinates) or the box</source>
        <translation> liegt über dem Arbeitsraum (workspace_max_mm[%d] = %.6g mm): prüfen Sie den Wert (mm, Roboterbasis-Koordinaten) oder den Arbeitsraum</translation>
    </message>
    <message>
        <source> is %.3f mm from </source>
        <translation> liegt %.3f mm von </translation>
    </message>
    <message>
        <source> (%s), less than 2 x datum_hole_diameter_mm = %.6g mm: one hole entered twice, or a typing error in a position</source>
        <translation> (%s) entfernt, weniger als 2 x datum_hole_diameter_mm = %.6g mm: eine Bohrung doppelt eingetragen oder ein Tippfehler in einer Position</translation>
    </message>
    <message>
        <source>must not be empty: the name of the cell this file describes</source>
        <translation>darf nicht leer sein: der Name der Zelle, die diese Datei beschreibt</translation>
    </message>
    <message>
        <source>must not be empty: the workpiece (part number) of the datum holes</source>
        <translation>darf nicht leer sein: das Werkstück (Teilenummer) der Bezugsbohrungen</translation>
    </message>
    <message>
        <source>is %.6g px, more than %.6g px: the camera&apos;s resolution in pixels</source>
        <translation>ist %.6g px, mehr als %.6g px: die Auflösung der Kamera in Pixeln</translation>
    </message>
    <message>
        <source>an angle in degrees</source>
        <translation>ein Winkel in Grad</translation>
    </message>
    <message>
        <source>the optical centre&apos;s distance from the surface (0: telecentric)</source>
        <translation>der Abstand des optischen Zentrums von der Oberfläche (0: telezentrisch)</translation>
    </message>
    <message>
        <source>the pressure foot&apos;s distance from the surface when measuring</source>
        <translation>der Abstand des Druckfußes von der Oberfläche beim Messen</translation>
    </message>
    <message>
        <source>is %.6g deg, must be in (0, 45]: more than 45 deg cannot tell the holes of a symmetric plate apart</source>
        <translation>ist %.6g deg, muss in (0, 45] liegen: mit mehr als 45 deg sind die Bohrungen einer symmetrischen Platte nicht zu unterscheiden</translation>
    </message>
    <message>
        <source>a direction move must keep the plate in view</source>
        <translation>eine Richtungsfahrt muss die Platte im Bild halten</translation>
    </message>
    <message>
        <source>the lift above the taught plate pose for the gauge series</source>
        <translation>der Hub über der geteachten Plattenpose für die Endmaßreihe</translation>
    </message>
    <message>
        <source>a spiral search step is a fraction of the camera&apos;s view</source>
        <translation>ein Spiralsuchschritt ist ein Bruchteil des Kamerabilds</translation>
    </message>
    <message>
        <source>the probes around the first datum hole must stay on the part</source>
        <translation>die Antastungen um die erste Bezugsbohrung müssen auf dem Teil bleiben</translation>
    </message>
    <message>
        <source>the datum holes&apos; diameter</source>
        <translation>der Durchmesser der Bezugsbohrungen</translation>
    </message>
    <message>
        <source>the plate&apos;s spindle centre hole&apos;s diameter</source>
        <translation>der Durchmesser der Spindelmittenbohrung der Platte</translation>
    </message>
    <message>
        <source>is %.6g mm, beyond +/-%.6g mm: give the box the robot&apos;s TCP must stay in (robot base coordinates, mm)</source>
        <translation>ist %.6g mm, jenseits von +/-%.6g mm: geben Sie den Arbeitsraum an, in dem der TCP des Roboters bleiben muss (Roboterbasis-Koordinaten, mm)</translation>
    </message>
    <message>
        <source>the box is only %.6g mm long in %s, less than %.6g mm: it cannot hold the plate and the part</source>
        <translation>der Arbeitsraum ist in %2$s nur %1$.6g mm lang, weniger als %3$.6g mm: er fasst Platte und Teil nicht</translation>
    </message>
    <message>
        <source>is %.6g mm, must be at least safety_height_mm + %.6g mm = %.6g mm: moves between holes pass this high above the part</source>
        <translation>ist %.6g mm, muss mindestens safety_height_mm + %.6g mm = %.6g mm sein: Fahrten zwischen Bohrungen verlaufen so hoch über dem Teil</translation>
    </message>
    <message>
        <source>is %.6g mm, more than %.6g mm above the part</source>
        <translation>ist %.6g mm, mehr als %.6g mm über dem Teil</translation>
    </message>
    <message>
        <source>the taught plate pose</source>
        <translation>die geteachte Plattenpose</translation>
    </message>
    <message>
        <source>the plate pose lifted by laser_calibration_lift_mm</source>
        <translation>die um laser_calibration_lift_mm angehobene Plattenpose</translation>
    </message>
    <message>
        <source>the nominal base&apos;s origin</source>
        <translation>der Ursprung der Sollbasis</translation>
    </message>
    <message>
        <source>the point clearance_height_mm above datum hole &apos;%s&apos;</source>
        <translation>der Punkt clearance_height_mm über der Bezugsbohrung &apos;%s&apos;</translation>
    </message>
    <message>
        <source>via pose %zu</source>
        <translation>Zwischenpose %zu</translation>
    </message>
    <message>
        <source> is %.1f mm from the nominal base&apos;s origin, more than %.6g mm: the holes lie on the part near its base; check the units (mm) and that the hole and nominal_base are both in robot base coordinates</source>
        <translation> liegt %.1f mm vom Ursprung der Sollbasis entfernt, mehr als %.6g mm: die Bohrungen liegen auf dem Teil nahe seiner Basis; prüfen Sie die Einheiten (mm) und dass Bohrung und nominal_base beide in Roboterbasis-Koordinaten stehen</translation>
    </message>
    <message>
        <source>is %.6g mm, above limits.%s (%.6g mm): green must not exceed red</source>
        <translation>ist %.6g mm, über limits.%s (%.6g mm): grün darf rot nicht überschreiten</translation>
    </message>
    <message>
        <source>the file has %zu bytes, more than a cell configuration can have (%zu): is it the right file?</source>
        <translation>die Datei hat %zu Bytes, mehr als eine Zellkonfiguration haben kann (%zu): ist es die richtige Datei?</translation>
    </message>
    <message>
        <source>JSON syntax error: </source>
        <translation>JSON-Syntaxfehler: </translation>
    </message>
    <message>
        <source>JSON error: </source>
        <translation>JSON-Fehler: </translation>
    </message>
    <message>
        <source>this key appears twice in its object (lines %d and %d); only the last would be read: remove one</source>
        <translation>dieser Schlüssel steht zweimal in seinem Objekt (Zeilen %d und %d); nur der letzte würde gelesen: entfernen Sie einen</translation>
    </message>
    <message>
        <source>... and %zu more problems (drillcal-cli cell-config check %s lists them all)</source>
        <translation>... und %zu weitere Probleme (drillcal-cli cell-config check %s listet alle auf)</translation>
    </message>
    <message>
        <source>could not be read: </source>
        <translation>konnte nicht gelesen werden: </translation>
    </message>
    <message>
        <source>cannot read the cell configuration file (does it exist?)</source>
        <translation>kann die Zellkonfigurationsdatei nicht lesen (existiert sie?)</translation>
    </message>
    <message>
        <source>reading the cell configuration file failed</source>
        <translation>das Lesen der Zellkonfigurationsdatei ist fehlgeschlagen</translation>
    </message>
    <message>
        <source>The cell configuration file %1$s is for cell &apos;%2$s&apos;, but the session is started for cell &apos;%3$s&apos; (sessions are filed under the start page&apos;s cell name): enter &apos;%2$s&apos; on the start page, or correct cell_name in the file.</source>
        <translation>Die Zellkonfigurationsdatei %1$s gilt für die Zelle &apos;%2$s&apos;, die Sitzung wird aber für die Zelle &apos;%3$s&apos; gestartet (Sitzungen werden unter dem Zellennamen der Startseite abgelegt): geben Sie &apos;%2$s&apos; auf der Startseite ein oder korrigieren Sie cell_name in der Datei.</translation>
    </message>
    <message>
        <source>null</source>
        <translation>null</translation>
    </message>
    <message>
        <source>true/false</source>
        <translation>true/false</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>ein Text</translation>
    </message>
    <message>
        <source>a list [...]</source>
        <translation>eine Liste [...]</translation>
    </message>
    <message>
        <source>an object {...}</source>
        <translation>ein Objekt {...}</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>eine Zahl</translation>
    </message>
    <message>
        <source>a value of another kind</source>
        <translation>ein Wert anderer Art</translation>
    </message>
    <message>
        <source>must be &quot;fit&quot; or &quot;check&quot;, is &quot;%s&quot;</source>
        <translation>muss &quot;fit&quot; oder &quot;check&quot; sein, ist &quot;%s&quot;</translation>
    </message>
    <message>
        <source>must be &quot;lsq&quot;, &quot;direct&quot; or &quot;two-hole&quot;, is &quot;%s&quot;</source>
        <translation>muss &quot;lsq&quot;, &quot;direct&quot; oder &quot;two-hole&quot; sein, ist &quot;%s&quot;</translation>
    </message>
    <message>
        <source>must be &quot;dark&quot;, &quot;bright&quot; or &quot;auto&quot;, is &quot;%s&quot;</source>
        <translation>muss &quot;dark&quot;, &quot;bright&quot; oder &quot;auto&quot; sein, ist &quot;%s&quot;</translation>
    </message>
    <message>
        <source>must be &quot;z&quot; or &quot;x&quot;, is &quot;%s&quot;</source>
        <translation>muss &quot;z&quot; oder &quot;x&quot; sein, ist &quot;%s&quot;</translation>
    </message>
    <message>
        <source>the name of the cell this file describes</source>
        <translation>der Name der Zelle, die diese Datei beschreibt</translation>
    </message>
    <message>
        <source>the workpiece (part number) of the datum holes</source>
        <translation>das Werkstück (Teilenummer) der Bezugsbohrungen</translation>
    </message>
    <message>
        <source>&quot;z&quot; or &quot;x&quot;: the tool axis that lies along the spindle</source>
        <translation>&quot;z&quot; oder &quot;x&quot;: die Werkzeugachse, die entlang der Spindel liegt</translation>
    </message>
    <message>
        <source>the camera&apos;s image width, px</source>
        <translation>die Bildbreite der Kamera, px</translation>
    </message>
    <message>
        <source>the camera&apos;s image height, px</source>
        <translation>die Bildhöhe der Kamera, px</translation>
    </message>
    <message>
        <source>the camera&apos;s nominal rotation about head +Z, deg</source>
        <translation>die Solldrehung der Kamera um Kopf +Z, deg</translation>
    </message>
    <message>
        <source>the optical centre&apos;s distance from the surface, mm (0: telecentric lens)</source>
        <translation>der Abstand des optischen Zentrums von der Oberfläche, mm (0: telezentrisches Objektiv)</translation>
    </message>
    <message>
        <source>the TCP-to-surface distance when measuring, mm</source>
        <translation>der Abstand TCP-Oberfläche beim Messen, mm</translation>
    </message>
    <message>
        <source>the TCP&apos;s distance from the part surface for moves between holes, mm</source>
        <translation>der Abstand des TCP von der Teiloberfläche bei Fahrten zwischen Bohrungen, mm</translation>
    </message>
    <message>
        <source>the lower corner [x, y, z] of the box the TCP must stay in (robot base, mm)</source>
        <translation>die untere Ecke [x, y, z] des Arbeitsraums, in dem der TCP bleiben muss (Roboterbasis, mm)</translation>
    </message>
    <message>
        <source>the upper corner [x, y, z] of the box the TCP must stay in (robot base, mm)</source>
        <translation>die obere Ecke [x, y, z] des Arbeitsraums, in dem der TCP bleiben muss (Roboterbasis, mm)</translation>
    </message>
    <message>
        <source>the calibration plate {name, holes, spindle_hole_mm, ...}</source>
        <translation>die Kalibrierplatte {name, holes, spindle_hole_mm, ...}</translation>
    </message>
    <message>
        <source>the plate&apos;s name</source>
        <translation>der Name der Platte</translation>
    </message>
    <message>
        <source>the plate&apos;s camera holes [{id, p_mm}, ...], P1 first</source>
        <translation>die Kamerabohrungen der Platte [{id, p_mm}, ...], P1 zuerst</translation>
    </message>
    <message>
        <source>the hole&apos;s id (&quot;P1&quot;, ...)</source>
        <translation>die Kennung der Bohrung (&quot;P1&quot;, ...)</translation>
    </message>
    <message>
        <source>the hole&apos;s position [x, y] in the plate frame, mm</source>
        <translation>die Position der Bohrung [x, y] im Plattenrahmen, mm</translation>
    </message>
    <message>
        <source>the spindle centre hole&apos;s position [x, y] in the plate frame, mm</source>
        <translation>die Position der Spindelmittenbohrung [x, y] im Plattenrahmen, mm</translation>
    </message>
    <message>
        <source>the taught plate pose {x, y, z, a, b, c} (base_from_tool, mm/deg)</source>
        <translation>die geteachte Plattenpose {x, y, z, a, b, c} (base_from_tool, mm/deg)</translation>
    </message>
    <message>
        <source>the plate&apos;s rotation in the camera image at the taught plate pose, deg</source>
        <translation>die Drehung der Platte im Kamerabild an der geteachten Plattenpose, deg</translation>
    </message>
    <message>
        <source>the direction calibration&apos;s moves [[x, y], ...], mm</source>
        <translation>die Fahrten der Richtungskalibrierung [[x, y], ...], mm</translation>
    </message>
    <message>
        <source>true or false: also sight the spindle centre hole with the camera</source>
        <translation>true oder false: auch die Spindelmittenbohrung mit der Kamera anvisieren</translation>
    </message>
    <message>
        <source>the gauge block heights of the laser calibration, mm</source>
        <translation>die Endmaßhöhen der Laserkalibrierung, mm</translation>
    </message>
    <message>
        <source>the lift above the taught plate pose for the gauge series, mm</source>
        <translation>der Hub über der geteachten Plattenpose für die Endmaßreihe, mm</translation>
    </message>
    <message>
        <source>n of the program&apos;s BASE_DATA[n], 1..32</source>
        <translation>n von BASE_DATA[n] des Programms, 1..32</translation>
    </message>
    <message>
        <source>BASE_DATA[n] of the robot program {x, y, z, a, b, c} (robot base, mm/deg)</source>
        <translation>BASE_DATA[n] des Roboterprogramms {x, y, z, a, b, c} (Roboterbasis, mm/deg)</translation>
    </message>
    <message>
        <source>the nominal datum holes [{id, p_mm, normal}, ...] in robot base coordinates</source>
        <translation>die Soll-Bezugsbohrungen [{id, p_mm, normal}, ...] in Roboterbasis-Koordinaten</translation>
    </message>
    <message>
        <source>the hole&apos;s position [x, y, z], robot base, mm</source>
        <translation>die Position der Bohrung [x, y, z], Roboterbasis, mm</translation>
    </message>
    <message>
        <source>the spiral search&apos;s step, mm</source>
        <translation>der Schritt der Spiralsuche, mm</translation>
    </message>
    <message>
        <source>the spiral search&apos;s rings, 0..10</source>
        <translation>die Ringe der Spiralsuche, 0..10</translation>
    </message>
    <message>
        <source>the radius of the laser probes around the first datum hole, mm</source>
        <translation>der Radius der Laserantastungen um die erste Bezugsbohrung, mm</translation>
    </message>
    <message>
        <source>the zone&apos;s name</source>
        <translation>der Name der Zone</translation>
    </message>
    <message>
        <source>n of the zone&apos;s BASE_DATA[n], 1..32</source>
        <translation>n von BASE_DATA[n] der Zone, 1..32</translation>
    </message>
    <message>
        <source>the ids of the zone&apos;s datum holes [&quot;P1&quot;, ...]</source>
        <translation>die Kennungen der Bezugsbohrungen der Zone [&quot;P1&quot;, ...]</translation>
    </message>
    <message>
        <source>the zone&apos;s program holes as indices into program_holes [0, 1, ...]</source>
        <translation>die Programmbohrungen der Zone als Indizes in program_holes [0, 1, ...]</translation>
    </message>
    <message>
        <source>green limit of the fit residual RMS, mm</source>
        <translation>Grüngrenze des RMS der Ausgleichs-Residuen, mm</translation>
    </message>
    <message>
        <source>red limit of the fit residual RMS, mm</source>
        <translation>Rotgrenze des RMS der Ausgleichs-Residuen, mm</translation>
    </message>
    <message>
        <source>green limit of the largest residual, mm</source>
        <translation>Grüngrenze des größten Residuums, mm</translation>
    </message>
    <message>
        <source>red limit of the largest residual, mm</source>
        <translation>Rotgrenze des größten Residuums, mm</translation>
    </message>
    <message>
        <source>green limit of the hole-distance error, mm</source>
        <translation>Grüngrenze des Bohrungsabstandsfehlers, mm</translation>
    </message>
    <message>
        <source>red limit of the hole-distance error, mm</source>
        <translation>Rotgrenze des Bohrungsabstandsfehlers, mm</translation>
    </message>
    <message>
        <source>green limit of the predicted error at the program&apos;s holes, mm</source>
        <translation>Grüngrenze des vorhergesagten Fehlers an den Programmbohrungen, mm</translation>
    </message>
    <message>
        <source>red limit of the predicted error at the program&apos;s holes, mm</source>
        <translation>Rotgrenze des vorhergesagten Fehlers an den Programmbohrungen, mm</translation>
    </message>
    <message>
        <source>largest plausible correction, mm</source>
        <translation>größte plausible Korrektur, mm</translation>
    </message>
    <message>
        <source>largest plausible correction, deg</source>
        <translation>größte plausible Korrektur, deg</translation>
    </message>
</context>
<context>
    <name>drillcal::workflow::Collector</name>
    <message>
        <source>must be a finite number</source>
        <translation>muss eine endliche Zahl sein</translation>
    </message>
</context>
<context>
    <name>drillcal::workflow::Decoder</name>
    <message>
        <source>must be %s, found %s</source>
        <translation>muss %s sein, ist aber %s</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>eine Zahl</translation>
    </message>
    <message>
        <source>must be a finite number</source>
        <translation>muss eine endliche Zahl sein</translation>
    </message>
    <message>
        <source>a whole number</source>
        <translation>eine ganze Zahl</translation>
    </message>
    <message>
        <source>must be a whole number, is %s</source>
        <translation>muss eine ganze Zahl sein, ist %s</translation>
    </message>
    <message>
        <source>true or false</source>
        <translation>true oder false</translation>
    </message>
    <message>
        <source>a string in double quotes</source>
        <translation>ein Text in doppelten Anführungszeichen</translation>
    </message>
    <message>
        <source>a list of %d numbers [x, y]</source>
        <translation>eine Liste von %d Zahlen [x, y]</translation>
    </message>
    <message>
        <source>a list of %d numbers [x, y, z]</source>
        <translation>eine Liste von %d Zahlen [x, y, z]</translation>
    </message>
    <message>
        <source> (it has %zu)</source>
        <translation> (sie hat %zu)</translation>
    </message>
    <message>
        <source>a pose {&quot;x&quot;: .., &quot;y&quot;: .., &quot;z&quot;: .., &quot;a&quot;: .., &quot;b&quot;: .., &quot;c&quot;: ..}</source>
        <translation>eine Pose {&quot;x&quot;: .., &quot;y&quot;: .., &quot;z&quot;: .., &quot;a&quot;: .., &quot;b&quot;: .., &quot;c&quot;: ..}</translation>
    </message>
    <message>
        <source>missing: the pose&apos;s %s (mm); a pose has x, y, z, a, b, c</source>
        <translation>fehlt: die Komponente %s der Pose (mm); eine Pose hat x, y, z, a, b, c</translation>
    </message>
    <message>
        <source>missing: the pose&apos;s %s (deg); a pose has x, y, z, a, b, c</source>
        <translation>fehlt: die Komponente %s der Pose (deg); eine Pose hat x, y, z, a, b, c</translation>
    </message>
    <message>
        <source>unknown key &apos;%s&apos;: a pose has x, y, z (mm) and a, b, c (deg)</source>
        <translation>unbekannter Schlüssel &apos;%s&apos;: eine Pose hat x, y, z (mm) und a, b, c (deg)</translation>
    </message>
</context>
<context>
    <name>drillcal::workflow::Fields</name>
    <message>
        <source>an object {...}</source>
        <translation>ein Objekt {...}</translation>
    </message>
    <message>
        <source>unknown key &apos;%s&apos;</source>
        <translation>unbekannter Schlüssel &apos;%s&apos;</translation>
    </message>
    <message>
        <source>missing: %s; a cell file must give it (docs/CELL_CONFIG.md)</source>
        <translation>fehlt: %s; eine Zelldatei muss es angeben (docs/CELL_CONFIG.md)</translation>
    </message>
    <message>
        <source>missing: %s</source>
        <translation>fehlt: %s</translation>
    </message>
</context>
<context>
    <name>drillcal::workflow::detail</name>
    <message>
        <source>hole detection: </source>
        <translation>Bohrungserkennung: </translation>
    </message>
    <message>
        <source>: up to the clearance height (%.0f mm above the higher end)</source>
        <translation>: hoch auf die Freifahrhöhe (%.0f mm über dem höheren Ende)</translation>
    </message>
    <message>
        <source>: via pose %zu of %zu</source>
        <translation>: über Pose %zu von %zu</translation>
    </message>
</context>
<context>
    <name>std</name>
    <message>
        <source>No user is set up on this PC (users file %s): nobody can sign in. An administrator adds the first user with &apos;drillcal-cli users add --role administrator NAME&apos;.</source>
        <translation>Auf diesem PC ist kein Benutzer eingerichtet (Benutzerdatei %s): niemand kann sich anmelden. Ein Administrator legt den ersten Benutzer mit &apos;drillcal-cli users add --role administrator NAME&apos; an.</translation>
    </message>
    <message>
        <source>The users file %s is damaged (</source>
        <translation>Die Benutzerdatei %s ist beschädigt (</translation>
    </message>
    <message>
        <source>): nobody can sign in until an administrator restores it from a backup (docs/ROLES.md).</source>
        <translation>): niemand kann sich anmelden, bis ein Administrator sie aus einer Sicherung wiederherstellt (docs/ROLES.md).</translation>
    </message>
    <message>
        <source>A user&apos;s name may not be empty.</source>
        <translation>Ein Benutzername darf nicht leer sein.</translation>
    </message>
    <message>
        <source>A user&apos;s name may have at most 64 characters.</source>
        <translation>Ein Benutzername darf höchstens 64 Zeichen haben.</translation>
    </message>
    <message>
        <source>A user&apos;s name may not contain control characters.</source>
        <translation>Ein Benutzername darf keine Steuerzeichen enthalten.</translation>
    </message>
    <message>
        <source>A user&apos;s name may not begin or end with a blank.</source>
        <translation>Ein Benutzername darf nicht mit einem Leerzeichen beginnen oder enden.</translation>
    </message>
    <message>
        <source>A password may not contain control characters.</source>
        <translation>Ein Passwort darf keine Steuerzeichen enthalten.</translation>
    </message>
    <message>
        <source>A password needs at least 8 characters.</source>
        <translation>Ein Passwort braucht mindestens 8 Zeichen.</translation>
    </message>
    <message>
        <source>: to the taught plate pose (spindle axis over the plate&apos;s spindle centre hole, pressure foot at the %.0f mm safety height above the plate)</source>
        <translation>: zur geteachten Plattenpose (Spindelachse über der Spindel-Mittenbohrung der Platte, Andruckfuß in %.0f mm Sicherheitshöhe über der Platte)</translation>
    </message>
    <message>
        <source>: no frame of the same method to compare.</source>
        <translation>: kein Koordinatensystem desselben Verfahrens zum Vergleich.</translation>
    </message>
    <message>
        <source>program holes</source>
        <translation>Programmbohrungen</translation>
    </message>
    <message>
        <source>datum holes</source>
        <translation>Bezugsbohrungen</translation>
    </message>
    <message>
        <source>: the frame moves the %d %s by up to %.4f mm (mean %.4f mm)</source>
        <translation>: das Koordinatensystem verschiebt die %d %s um bis zu %.4f mm (Mittel %.4f mm)</translation>
    </message>
    <message>
        <source>; fit RMS %.4f -&gt; %.4f mm</source>
        <translation>; Ausgleichs-RMS %.4f -&gt; %.4f mm</translation>
    </message>
    <message>
        <source>; predicted error %.4f -&gt; %.4f mm rms radial</source>
        <translation>; vorhergesagter Fehler %.4f -&gt; %.4f mm rms radial</translation>
    </message>
    <message>
        <source>the robot arrived at the target</source>
        <translation>der Roboter hat das Ziel erreicht</translation>
    </message>
    <message>
        <source>the robot program refused the target because it is farther from the current position than its step limit (error 1); move the robot closer by hand or check the target</source>
        <translation>das Roboterprogramm hat das Ziel abgelehnt, weil es weiter von der aktuellen Position entfernt ist als seine Schrittgrenze (Fehler 1); fahren Sie den Roboter von Hand näher heran oder prüfen Sie das Ziel</translation>
    </message>
    <message>
        <source>the robot program refused the velocity (error 2); choose a velocity within the limit set in drillcal_move.src</source>
        <translation>das Roboterprogramm hat die Geschwindigkeit abgelehnt (Fehler 2); wählen Sie eine Geschwindigkeit innerhalb der in drillcal_move.src gesetzten Grenze</translation>
    </message>
    <message>
        <source>the robot program refused the target because it is outside its workspace limits (error 3); check the target</source>
        <translation>das Roboterprogramm hat das Ziel abgelehnt, weil es außerhalb seiner Arbeitsraumgrenzen liegt (Fehler 3); prüfen Sie das Ziel</translation>
    </message>
    <message>
        <source>the robot program dropped the request because its deadline had passed (error 4): it was given up on by drillcal and is never run; repeat the step</source>
        <translation>das Roboterprogramm hat den Auftrag verworfen, weil seine Frist abgelaufen war (Fehler 4): drillcal hat ihn aufgegeben, er wird nie ausgeführt; wiederholen Sie den Schritt</translation>
    </message>
    <message>
        <source>the robot program refused the target because its orientation change is larger than the program&apos;s limit ORI_MAX (error 5); check the target</source>
        <translation>das Roboterprogramm hat das Ziel abgelehnt, weil seine Orientierungsänderung größer ist als die Programmgrenze ORI_MAX (Fehler 5); prüfen Sie das Ziel</translation>
    </message>
    <message>
        <source>the robot program refuses every motion until the workspace box X_MIN..Z_MAX is set in drillcal_move.src (error 6); see docs/COMMISSIONING.md</source>
        <translation>das Roboterprogramm lehnt jede Bewegung ab, bis der Arbeitsraum X_MIN..Z_MAX in drillcal_move.src gesetzt ist (Fehler 6); siehe docs/COMMISSIONING.md</translation>
    </message>
    <message>
        <source>the motion was aborted because drillcal withdrew the request (error 7); the robot stopped on its way, check where it is</source>
        <translation>die Bewegung wurde abgebrochen, weil drillcal den Auftrag zurückgezogen hat (Fehler 7); der Roboter hat unterwegs angehalten, prüfen Sie, wo er steht</translation>
    </message>
    <message>
        <source>the robot program reported error %d (see drillcal_move.src)</source>
        <translation>das Roboterprogramm meldete Fehler %d (siehe drillcal_move.src)</translation>
    </message>
    <message>
        <source>T1: manual reduced speed (at most 250 mm/s): hold the enabling switch and press Start on the pendant for every motion</source>
        <translation>T1: Hand mit reduzierter Geschwindigkeit (höchstens 250 mm/s): für jede Bewegung Zustimmtaster halten und Start am Handbediengerät drücken</translation>
    </message>
    <message>
        <source>T2: manual at programmed speed: hold the enabling switch and press Start; only for trained staff, keep clear</source>
        <translation>T2: Hand mit programmierter Geschwindigkeit: Zustimmtaster halten und Start drücken; nur für geschultes Personal, Abstand halten</translation>
    </message>
    <message>
        <source>AUT: automatic from the pendant: the robot moves without the enabling switch; the cell must be closed</source>
        <translation>AUT: Automatik vom Handbediengerät: der Roboter fährt ohne Zustimmtaster; die Zelle muss geschlossen sein</translation>
    </message>
    <message>
        <source>EXT: automatic from the cell PLC (CELL.SRC): the robot moves without the enabling switch; the cell must be closed</source>
        <translation>EXT: Automatik von der Zellen-SPS (CELL.SRC): der Roboter fährt ohne Zustimmtaster; die Zelle muss geschlossen sein</translation>
    </message>
    <message>
        <source>unknown operating mode &apos;%s&apos;</source>
        <translation>unbekannte Betriebsart &apos;%s&apos;</translation>
    </message>
    <message>
        <source> (hold enabling switch)</source>
        <translation> (Zustimmtaster halten)</translation>
    </message>
    <message>
        <source> - override %d %%</source>
        <translation> - Override %d %%</translation>
    </message>
    <message>
        <source> - override ?</source>
        <translation> - Override ?</translation>
    </message>
    <message>
        <source> - drives ready</source>
        <translation> - Antriebe bereit</translation>
    </message>
    <message>
        <source> - drives OFF</source>
        <translation> - Antriebe AUS</translation>
    </message>
    <message>
        <source> - program running</source>
        <translation> - Programm läuft</translation>
    </message>
    <message>
        <source> - program not running</source>
        <translation> - Programm läuft nicht</translation>
    </message>
    <message>
        <source> - STOP message</source>
        <translation> - STOP-Meldung</translation>
    </message>
    <message>
        <source>Run %d against run %d</source>
        <translation>Lauf %d gegen Lauf %d</translation>
    </message>
    <message>
        <source>Run %d (%s) against run %d</source>
        <translation>Lauf %d (%s) gegen Lauf %d</translation>
    </message>
    <message>
        <source>; verdict %s -&gt; %s.</source>
        <translation>; Bewertung %s -&gt; %s.</translation>
    </message>
    <message>
        <source>predicted error at the %zu program holes up to %.4f mm rms radial, 95 %% within %.4f mm</source>
        <translation>vorhergesagter Fehler an den %zu Programmbohrungen bis %.4f mm rms radial, 95 %% innerhalb %.4f mm</translation>
    </message>
    <message>
        <source>%s is locked for %lld s more after %d wrong passwords.</source>
        <translation>%1$s ist nach %3$d falschen Passwörtern noch %2$lld s gesperrt.</translation>
    </message>
    <message>
        <source>Wrong password for %s: locked for %lld s after %d wrong passwords.</source>
        <translation>Falsches Passwort für %1$s: nach %3$d falschen Passwörtern für %2$lld s gesperrt.</translation>
    </message>
    <message>
        <source>Wrong password for %s (%d try left before a lockout).</source>
        <translation>Falsches Passwort für %s (noch %d Versuch bis zur Sperre).</translation>
    </message>
    <message>
        <source>Wrong password for %s (%d tries left before a lockout).</source>
        <translation>Falsches Passwort für %s (noch %d Versuche bis zur Sperre).</translation>
    </message>
    <message>
        <source>%s is an %s: only an %s may %s.</source>
        <translation>%s ist %s: nur ein %s darf %s.</translation>
    </message>
    <message>
        <source>%s is an %s: only an %s or an administrator may %s.</source>
        <translation>%s ist %s: nur ein %s oder ein Administrator darf %s.</translation>
    </message>
    <message>
        <source>datum hole &apos;%s&apos;</source>
        <translation>Bezugsbohrung &apos;%s&apos;</translation>
    </message>
    <message>
        <source>program hole %zu</source>
        <translation>Programmbohrung %zu</translation>
    </message>
    <message>
        <source>a measured value (%s)</source>
        <translation>ein Messwert (%s)</translation>
    </message>
    <message>
        <source>sensor error / alarm (%s): the amplifier reports an error instead of a distance; check the sensor head, its cable and connector on the amplifier, and the amplifier&apos;s display for an alarm or error code (head disconnected or faulty, laser emission stopped)</source>
        <translation>Sensorfehler / Alarm (%s): der Verstärker meldet einen Fehler statt eines Abstands; prüfen Sie den Sensorkopf, sein Kabel und den Stecker am Verstärker sowie die Anzeige des Verstärkers auf einen Alarm- oder Fehlercode (Kopf getrennt oder defekt, Laseremission gestoppt)</translation>
    </message>
    <message>
        <source>over range (%s): the surface is too far from the sensor head, beyond its measuring range; move the sensor closer to the surface and check that the laser spot falls on the part</source>
        <translation>Messbereich überschritten (%s): die Oberfläche ist zu weit vom Sensorkopf entfernt, jenseits seines Messbereichs; bringen Sie den Sensor näher an die Oberfläche und prüfen Sie, dass der Laserpunkt auf das Teil fällt</translation>
    </message>
    <message>
        <source>under range (%s): the surface is too close to the sensor head, below its measuring range; move the sensor away from the surface</source>
        <translation>Messbereich unterschritten (%s): die Oberfläche ist zu nahe am Sensorkopf, unterhalb seines Messbereichs; bewegen Sie den Sensor von der Oberfläche weg</translation>
    </message>
    <message>
        <source>invalid value, not measured yet (%s): the amplifier has no valid measurement: it is still warming up after power-on, no light returns from the surface (nothing in front of the head, or a dark, transparent, steep or mirror-like surface) or the laser is stopped; wait a few seconds after power-on, check that the laser spot falls on the part, that the sensor head is connected and that the amplifier is measuring</source>
        <translation>ungültiger Wert, noch nicht gemessen (%s): der Verstärker hat keine gültige Messung: er wärmt nach dem Einschalten noch auf, von der Oberfläche kommt kein Licht zurück (nichts vor dem Kopf oder eine dunkle, transparente, steile oder spiegelnde Oberfläche) oder der Laser ist gestoppt; warten Sie nach dem Einschalten einige Sekunden, prüfen Sie, dass der Laserpunkt auf das Teil fällt, der Sensorkopf angeschlossen ist und der Verstärker misst</translation>
    </message>
    <message>
        <source>unknown value kind (%s)</source>
        <translation>unbekannte Wertart (%s)</translation>
    </message>
    <message>
        <source>error code %s (not in drillcal&apos;s list of DL-EN1 codes; look it up in the unit&apos;s manual)</source>
        <translation>Fehlercode %s (nicht in drillcals Liste der DL-EN1-Codes; schlagen Sie ihn im Handbuch des Geräts nach)</translation>
    </message>
    <message>
        <source>%s succeeded</source>
        <translation>%s erfolgreich</translation>
    </message>
    <message>
        <source>the camera did not recognise the command %s (status 0); check the camera firmware supports Native Mode %s</source>
        <translation>die Kamera hat den Befehl %s nicht erkannt (Status 0); prüfen Sie, dass die Kamera-Firmware Native Mode %s unterstützt</translation>
    </message>
    <message>
        <source>the camera could not execute %s (status -1, e.g. an invalid spreadsheet cell or trigger setting)</source>
        <translation>die Kamera konnte %s nicht ausführen (Status -1, z. B. eine ungültige Tabellenzelle oder Triggereinstellung)</translation>
    </message>
    <message>
        <source>the camera could not execute %s (status -2); check that the job is loaded and the trigger is set to Manual/Network</source>
        <translation>die Kamera konnte %s nicht ausführen (Status -2); prüfen Sie, dass der Job geladen und der Trigger auf Manual/Network gestellt ist</translation>
    </message>
    <message>
        <source>the camera is out of memory (status -4 to %s); restart the job or reduce the image size</source>
        <translation>die Kamera hat keinen Speicher mehr (Status -4 auf %s); starten Sie den Job neu oder verkleinern Sie das Bild</translation>
    </message>
    <message>
        <source>the user has no Full Access (status -6 to %s); log in as admin or grant Full Access in the camera&apos;s user list</source>
        <translation>der Benutzer hat keinen Full Access (Status -6 auf %s); melden Sie sich als admin an oder gewähren Sie Full Access in der Benutzerliste der Kamera</translation>
    </message>
    <message>
        <source>the camera answered %s with status %d (see the In-Sight manual)</source>
        <translation>die Kamera beantwortete %s mit Status %d (siehe In-Sight-Handbuch)</translation>
    </message>
    <message>
        <source>acceptance limits from the cell file %s (its `limits`; Settings &gt; Tolerances are not used for this cell)</source>
        <translation>Annahmegrenzen aus der Zelldatei %s (ihre `limits`; Einstellungen &gt; Toleranzen gelten für diese Zelle nicht)</translation>
    </message>
    <message>
        <source>acceptance limits from Settings &gt; Tolerances (the cell file %s has no `limits`)</source>
        <translation>Annahmegrenzen aus Einstellungen &gt; Toleranzen (die Zelldatei %s hat keine `limits`)</translation>
    </message>
    <message>
        <source> (docs/CELL_CONFIG.md lists every key)</source>
        <translation> (docs/CELL_CONFIG.md listet jeden Schlüssel auf)</translation>
    </message>
    <message>
        <source> (did you mean &apos;%s&apos;?)</source>
        <translation> (meinten Sie &apos;%s&apos;?)</translation>
    </message>
</context>
</TS>
