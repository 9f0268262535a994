<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>BaseDetectionPage</name>
    <message>
        <source>Choose the method, then press Measure: the camera is centred on each datum hole in turn, the laser measures its height, and the compensation frame is fitted. Three-hole shows the direct and the least-squares frame side by side.</source>
        <translation>Verfahren wählen, dann Messen drücken: Die Kamera wird nacheinander über jeder Bezugsbohrung zentriert, der Laser misst ihre Höhe, und der Kompensationsrahmen wird angepasst. Das Dreilochverfahren zeigt den direkten und den Ausgleichsrahmen nebeneinander.</translation>
    </message>
    <message>
        <source>Measure datum holes</source>
        <translation>Bezugsbohrungen messen</translation>
    </message>
    <message>
        <source>Three-hole (direct + least squares)</source>
        <translation>Dreiloch (direkt + Ausgleich)</translation>
    </message>
    <message>
        <source>Two-hole</source>
        <translation>Zweiloch</translation>
    </message>
    <message>
        <source>The results shown are of the %1 run %2; press Measure for a %3 run, or choose %1 again.</source>
        <translation>Die angezeigten Ergebnisse stammen aus Lauf %2 (%1); Messen drücken für einen Lauf im %3, oder wieder %1 wählen.</translation>
    </message>
    <message>
        <source>Plan: captures per hole</source>
        <translation>Plan: Aufnahmen je Bohrung</translation>
    </message>
    <message>
        <source>Captures per datum hole, each from an independent approach: the plan shows the predicted error for it and the step measures with it (a value other than the cell file&apos;s repeats_per_hole is written to the audit log).</source>
        <translation>Aufnahmen je Bezugsbohrung, jede aus einer unabhängigen Anfahrt: Der Plan zeigt den dafür vorhergesagten Fehler, und der Schritt misst damit (ein anderer Wert als repeats_per_hole der Zellendatei wird im Prüfprotokoll vermerkt).</translation>
    </message>
    <message>
        <source>No datum hole measured yet.</source>
        <translation>Noch keine Bezugsbohrung gemessen.</translation>
    </message>
    <message>
        <source>Hole</source>
        <translation>Bohrung</translation>
    </message>
    <message>
        <source>state</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>residual mm</source>
        <translation>Residuum mm</translation>
    </message>
    <message>
        <source>|d|/sigma</source>
        <translation>|d|/sigma</translation>
    </message>
    <message>
        <source>3 sigma used</source>
        <translation>3-Sigma-Anteil</translation>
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
        <source>laser mm</source>
        <translation>Laser mm</translation>
    </message>
    <message>
        <source>Datum holes, most suspect first: the residual against the frame over what the uncertainty budget predicts for it. Beyond 100 % of its 3-sigma envelope a hole is flagged; select it to re-measure or exclude it.</source>
        <translation>Bezugsbohrungen, die auffälligste zuerst: das Residuum gegen den Rahmen im Verhältnis zu dem, was das Unsicherheitsbudget dafür vorhersagt. Über 100 % ihrer 3-Sigma-Hülle wird eine Bohrung markiert; auswählen, um sie nachzumessen oder auszuschließen.</translation>
    </message>
    <message>
        <source>Re-measure hole...</source>
        <translation>Bohrung nachmessen...</translation>
    </message>
    <message>
        <source>The robot drives back to the selected datum hole and measures it again; the frames are re-solved. The old observation stays stored.</source>
        <translation>Der Roboter fährt zurück zur gewählten Bezugsbohrung und misst sie erneut; die Rahmen werden neu berechnet. Die alte Messung bleibt gespeichert.</translation>
    </message>
    <message>
        <source>Exclude from fit...</source>
        <translation>Ausschließen...</translation>
    </message>
    <message>
        <source>Leaves the selected fit hole out of every frame and re-solves; reversible (Include in fit).</source>
        <translation>Lässt die gewählte Anpassungsbohrung in jedem Rahmen weg und berechnet neu; umkehrbar (Wieder aufnehmen).</translation>
    </message>
    <message>
        <source>Engineer override of the head check...</source>
        <translation>Kopfprüfung übersteuern (Ingenieur)...</translation>
    </message>
    <message>
        <source>A head check found the measuring head drifted since its calibration. Recalibrate (steps 1-3); or an engineer lets base detection run with this head, with a reason (both are written to the audit log).</source>
        <translation>Eine Kopfprüfung hat ergeben, dass der Messkopf seit seiner Kalibrierung gedriftet ist. Neu kalibrieren (Schritte 1-3); oder ein Ingenieur lässt die Basiserkennung mit diesem Kopf laufen, mit Begründung (beides wird im Prüfprotokoll vermerkt).</translation>
    </message>
    <message>
        <source>&lt;i&gt;Plan: known once steps 1-3 are done.&lt;/i&gt;</source>
        <translation>&lt;i&gt;Plan: bekannt, sobald die Schritte 1-3 abgeschlossen sind.&lt;/i&gt;</translation>
    </message>
    <message>
        <source>&lt;i&gt;No frame yet.&lt;/i&gt;&lt;p&gt;%1&lt;/p&gt;</source>
        <translation>&lt;i&gt;Noch kein Rahmen.&lt;/i&gt;&lt;p&gt;%1&lt;/p&gt;</translation>
    </message>
    <message>
        <source> | laser %1 mm</source>
        <translation> | Laser %1 mm</translation>
    </message>
    <message>
        <source>&lt;i&gt;Plan: %1&lt;/i&gt;</source>
        <translation>&lt;i&gt;Plan: %1&lt;/i&gt;</translation>
    </message>
    <message>
        <source>Include in fit...</source>
        <translation>Wieder aufnehmen...</translation>
    </message>
    <message>
        <source>Engineer override of the head check</source>
        <translation>Kopfprüfung übersteuern (Ingenieur)</translation>
    </message>
    <message>
        <source>The head check refused base detection: %1&lt;p&gt;Why may base detection run with this head?</source>
        <translation>Die Kopfprüfung hat die Basiserkennung abgelehnt: %1&lt;p&gt;Warum darf die Basiserkennung mit diesem Kopf laufen?</translation>
    </message>
    <message>
        <source>No override: it needs an engineer&apos;s sign-in and a reason.</source>
        <translation>Keine Übersteuerung: Dafür sind die Anmeldung eines Ingenieurs und eine Begründung nötig.</translation>
    </message>
    <message>
        <source>No override: %1</source>
        <translation>Keine Übersteuerung: %1</translation>
    </message>
    <message>
        <source>Override by %1 recorded for this session: press Measure to run base detection.</source>
        <translation>Übersteuerung durch %1 für diese Sitzung vermerkt: Messen drücken, um die Basiserkennung zu starten.</translation>
    </message>
    <message>
        <source>Re-measure %1</source>
        <translation>%1 nachmessen</translation>
    </message>
    <message>
        <source>Why? The reason is stored in the session&apos;s audit log with your name.</source>
        <translation>Warum? Die Begründung wird mit Ihrem Namen im Prüfprotokoll der Sitzung gespeichert.</translation>
    </message>
    <message>
        <source>Nothing was changed: say why %1 is %2.</source>
        <translation>Nichts geändert: Geben Sie an, warum %1 %2 wird.</translation>
    </message>
    <message>
        <source>re-measured</source>
        <translation>nachgemessen</translation>
    </message>
    <message>
        <source>excluded</source>
        <translation>ausgeschlossen</translation>
    </message>
    <message>
        <source>included again</source>
        <translation>wieder aufgenommen</translation>
    </message>
    <message>
        <source>OUTLIER?</source>
        <translation>AUSREISSER?</translation>
    </message>
    <message>
        <source>in fit</source>
        <translation>in Anpassung</translation>
    </message>
    <message>
        <source>check, OUTLIER?</source>
        <translation>Kontrolle, AUSREISSER?</translation>
    </message>
    <message>
        <source>check</source>
        <translation>Kontrolle</translation>
    </message>
    <message>
        <source>, re-measured</source>
        <translation>, nachgemessen</translation>
    </message>
    <message>
        <source>measurement %1; search %2 images, %3 centring moves</source>
        <translation>Messung %1; Suche %2 Bilder, %3 Zentrierfahrten</translation>
    </message>
    <message>
        <source>
excluded: %1</source>
        <translation>
ausgeschlossen: %1</translation>
    </message>
    <message>
        <source>
flagged: %1</source>
        <translation>
markiert: %1</translation>
    </message>
    <message>
        <source>Run %1 (%2): %3 datum holes measured, stored %4.</source>
        <translation>Lauf %1 (%2): %3 Bezugsbohrungen gemessen, gespeichert %4.</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Before: run %1&lt;/b&gt;&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Vorher: Lauf %1&lt;/b&gt;&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;After: run %1&lt;/b&gt; (%2)&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Nachher: Lauf %1&lt;/b&gt; (%2)&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;i&gt;The two-hole method uses P1, P2 and the surface normal measured at P1; choose three-hole to compare the direct and least-squares frames.&lt;/i&gt;</source>
        <translation>&lt;i&gt;Das Zweilochverfahren nutzt P1, P2 und die bei P1 gemessene Flächennormale; Dreilochverfahren wählen, um den direkten und den Ausgleichsrahmen zu vergleichen.&lt;/i&gt;</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#6a1b9a&apos;&gt;&lt;b&gt;Virtual cell truth:&lt;/b&gt; largest error at the datum holes: %1&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#6a1b9a&apos;&gt;&lt;b&gt;Wahrheit der virtuellen Zelle:&lt;/b&gt; größter Fehler an den Bezugsbohrungen: %1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>Three-hole direct</source>
        <translation>Dreilochverfahren direkt</translation>
    </message>
    <message>
        <source>Three-hole least squares</source>
        <translation>Dreilochverfahren Ausgleichsrechnung</translation>
    </message>
    <message>
        <source>Two-hole (P1 normal)</source>
        <translation>Zweilochverfahren (Normale bei P1)</translation>
    </message>
    <message>
        <source>&lt;p style=&apos;color:#c62828&apos;&gt;Could not run: %1&lt;/p&gt;</source>
        <translation>&lt;p style=&apos;color:#c62828&apos;&gt;Konnte nicht ausgeführt werden: %1&lt;/p&gt;</translation>
    </message>
    <message>
        <source>no result</source>
        <translation>kein Ergebnis</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Correction C = actual_from_nominal&lt;/b&gt; (robot base)&lt;br&gt;X %1 &amp;nbsp;Y %2 &amp;nbsp;Z %3 mm&lt;br&gt;A %4 &amp;nbsp;B %5 &amp;nbsp;C %6 deg&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Korrektur C = actual_from_nominal&lt;/b&gt; (Roboterbasis)&lt;br&gt;X %1 &amp;nbsp;Y %2 &amp;nbsp;Z %3 mm&lt;br&gt;A %4 &amp;nbsp;B %5 &amp;nbsp;C %6 deg&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Uncertainty (1 sigma)&lt;/b&gt;: t %1 / %2 / %3 mm, r %4 / %5 / %6 deg&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Unsicherheit (1 Sigma)&lt;/b&gt;: t %1 / %2 / %3 mm, r %4 / %5 / %6 deg&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Predicted error at the %1 program holes&lt;/b&gt;: worst %2 mm rms radial (mean %3 mm); 95 % of the error within %4 mm&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Vorhergesagter Fehler an den %1 Programmbohrungen&lt;/b&gt;: schlechtester %2 mm RMS radial (Mittel %3 mm); 95 % des Fehlers innerhalb %4 mm&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;Residuals against the budget: chi&amp;sup2; %1 on %2 dof, variance factor %3 (p = %4)&lt;/p&gt;</source>
        <translation>&lt;p&gt;Residuen gegen das Budget: Chi&amp;sup2; %1 bei %2 Freiheitsgraden, Varianzfaktor %3 (p = %4)&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Uncertainty budget&lt;/b&gt; at the worst program hole (share of the variance, u):</source>
        <translation>&lt;p&gt;&lt;b&gt;Unsicherheitsbudget&lt;/b&gt; an der schlechtesten Programmbohrung (Anteil an der Varianz, u):</translation>
    </message>
    <message>
        <source>, all holes</source>
        <translation>, alle Bohrungen</translation>
    </message>
    <message>
        <source>&lt;p&gt;Fit RMS %1 mm, max %2 mm</source>
        <translation>&lt;p&gt;Anpassung RMS %1 mm, max. %2 mm</translation>
    </message>
    <message>
        <source>; check holes RMS %1, max %2 mm</source>
        <translation>; Kontrollbohrungen RMS %1, max. %2 mm</translation>
    </message>
    <message>
        <source>&lt;table cellpadding=&apos;1&apos; cellspacing=&apos;0&apos; border=&apos;0&apos;&gt;&lt;tr&gt;&lt;th align=&apos;left&apos;&gt;Hole&lt;/th&gt;&lt;th&gt;dX&lt;/th&gt;&lt;th&gt;dY&lt;/th&gt;&lt;th&gt;dZ&lt;/th&gt;&lt;th&gt;|d| mm&lt;/th&gt;&lt;/tr&gt;</source>
        <translation>&lt;table cellpadding=&apos;1&apos; cellspacing=&apos;0&apos; border=&apos;0&apos;&gt;&lt;tr&gt;&lt;th align=&apos;left&apos;&gt;Bohrung&lt;/th&gt;&lt;th&gt;dX&lt;/th&gt;&lt;th&gt;dY&lt;/th&gt;&lt;th&gt;dZ&lt;/th&gt;&lt;th&gt;|d| mm&lt;/th&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source> (check)</source>
        <translation> (Kontrolle)</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Hole distances&lt;/b&gt; measured - nominal:&lt;br&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Bohrungsabstände&lt;/b&gt; gemessen - nominal:&lt;br&gt;</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>at least %1 %</source>
        <translation>mindestens %1 %</translation>
    </message>
    <message>
        <source>&lt;b&gt;Plan&lt;/b&gt; (predicted before measuring from the uncertainty budget, the head calibration and the declared robot RP %1 mm)&lt;br&gt;Fit holes: %2; check holes: %3; %4 capture(s) per hole, each from an independent approach (%5 captures)</source>
        <translation>&lt;b&gt;Plan&lt;/b&gt; (vor der Messung vorhergesagt aus dem Unsicherheitsbudget, der Kopfkalibrierung und der angegebenen Roboter-RP %1 mm)&lt;br&gt;Anpassungsbohrungen: %2; Kontrollbohrungen: %3; %4 Aufnahme(n) je Bohrung, jede aus einer unabhängigen Anfahrt (%5 Aufnahmen)</translation>
    </message>
    <message>
        <source> &lt;i&gt;(the step measures this many; the cell file&apos;s repeats_per_hole is %1)&lt;/i&gt;</source>
        <translation> &lt;i&gt;(der Schritt misst so viele; repeats_per_hole der Zellendatei ist %1)&lt;/i&gt;</translation>
    </message>
    <message>
        <source>Predicted error at the %1 program holes: worst %2 mm rms radial, 99 % within %3 mm; all within the tolerance %4 mm: %5 (target %6 %) - %7</source>
        <translation>Vorhergesagter Fehler an den %1 Programmbohrungen: schlechtester %2 mm RMS radial, 99 % innerhalb %3 mm; alle innerhalb der Toleranz %4 mm: %5 (Ziel %6 %) - %7</translation>
    </message>
    <message>
        <source>meets the tolerance</source>
        <translation>hält die Toleranz ein</translation>
    </message>
    <message>
        <source>does not meet the tolerance</source>
        <translation>hält die Toleranz nicht ein</translation>
    </message>
    <message>
        <source>&lt;br&gt;Repeats reduce %1 % of that variance (robot repeatability, laser and detector noise); the calibration and the datum tolerance stay.</source>
        <translation>&lt;br&gt;Wiederholungen verringern %1 % dieser Varianz (Wiederholgenauigkeit des Roboters, Rauschen von Laser und Detektor); Kalibrierung und Bezugstoleranz bleiben.</translation>
    </message>
    <message>
        <source>&lt;br&gt;Option: %1 captures per hole: 99 % within %2 mm, all within tolerance %3</source>
        <translation>&lt;br&gt;Option: %1 Aufnahmen je Bohrung: 99 % innerhalb %2 mm, alle innerhalb der Toleranz %3</translation>
    </message>
    <message>
        <source>&lt;br&gt;Option: %1 as fit hole(s): 99 % within %2 mm, all within tolerance %3</source>
        <translation>&lt;br&gt;Option: %1 als Anpassungsbohrung(en): 99 % innerhalb %2 mm, alle innerhalb der Toleranz %3</translation>
    </message>
    <message>
        <source>&lt;br&gt;The holes shown meet the tolerance from %1 captures per hole.</source>
        <translation>&lt;br&gt;Die gezeigten Bohrungen halten die Toleranz ab %1 Aufnahmen je Bohrung ein.</translation>
    </message>
    <message>
        <source>&lt;br&gt;No number of captures up to %1 meets the tolerance with these holes: the calibration&apos;s share dominates.</source>
        <translation>&lt;br&gt;Keine Anzahl von Aufnahmen bis %1 hält mit diesen Bohrungen die Toleranz ein: Der Anteil der Kalibrierung überwiegt.</translation>
    </message>
    <message>
        <source>Zone</source>
        <translation>Zone</translation>
    </message>
    <message>
        <source>Base</source>
        <translation>Basis</translation>
    </message>
    <message>
        <source>Datum holes</source>
        <translation>Bezugsbohrungen</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation>Gemessen</translation>
    </message>
    <message>
        <source>Every compensation zone of the part: each has its own datum holes, its own frame and base. Click a measured zone to show its frame below.</source>
        <translation>Alle Kompensationszonen des Bauteils: Jede hat eigene Bezugsbohrungen, einen eigenen Rahmen und eine eigene Basis. Eine gemessene Zone anklicken, um ihren Rahmen unten anzuzeigen.</translation>
    </message>
    <message>
        <source>-</source>
        <translation>-</translation>
    </message>
    <message>
        <source>not yet</source>
        <translation>noch nicht</translation>
    </message>
    <message>
        <source>Zone %1, BASE_DATA[%2]: </source>
        <translation>Zone %1, BASE_DATA[%2]: </translation>
    </message>
    <message>
        <source>run %1</source>
        <translation>Lauf %1</translation>
    </message>
    <message>
        <source>two-hole</source>
        <translation>Zweilochverfahren</translation>
    </message>
    <message>
        <source>three-hole</source>
        <translation>Dreilochverfahren</translation>
    </message>
    <message>
        <source>direct</source>
        <translation>direkt</translation>
    </message>
    <message>
        <source>least squares</source>
        <translation>Ausgleichsrechnung</translation>
    </message>
    <message>
        <source>Predicted error</source>
        <translation>Vorhergesagter Fehler</translation>
    </message>
    <message>
        <source>%1 mm rms, 95 % within %2 mm</source>
        <translation>%1 mm RMS, 95 % innerhalb %2 mm</translation>
    </message>
    <message>
        <source>Predicted error of the zone&apos;s frame at its %1 program holes: the worst hole&apos;s rms radial error and the radius holding 95 % of its error.</source>
        <translation>Vorhergesagter Fehler des Zonenrahmens an seinen %1 Programmbohrungen: der RMS-Radialfehler der schlechtesten Bohrung und der Radius, in dem 95 % ihres Fehlers liegen.</translation>
    </message>
    <message>
        <source>Exclude %1 from the fit (engineer)</source>
        <translation>%1 aus der Anpassung ausschließen (Ingenieur)</translation>
    </message>
    <message>
        <source>Include %1 in the fit (engineer)</source>
        <translation>%1 wieder in die Anpassung aufnehmen (Ingenieur)</translation>
    </message>
    <message>
        <source>Leaving %1 out of the fit changes the compensation frame: an engineer signs it.&lt;p&gt;Why is %1 excluded?</source>
        <translation>Wird %1 aus der Anpassung weggelassen, ändert sich der Kompensationsrahmen: ein Ingenieur zeichnet das ab.&lt;p&gt;Warum wird %1 ausgeschlossen?</translation>
    </message>
    <message>
        <source>Taking %1 into the fit again changes the compensation frame: an engineer signs it.&lt;p&gt;Why is %1 included again?</source>
        <translation>Wird %1 wieder in die Anpassung aufgenommen, ändert sich der Kompensationsrahmen: ein Ingenieur zeichnet das ab.&lt;p&gt;Warum wird %1 wieder aufgenommen?</translation>
    </message>
    <message>
        <source>Nothing was changed: %1 is %2 only with an engineer&apos;s sign-in and a reason.</source>
        <translation>Nichts geändert: %1 wird nur mit der Anmeldung eines Ingenieurs und einer Begründung %2.</translation>
    </message>
    <message>
        <source>Nothing was changed: %1</source>
        <translation>Nichts geändert: %1</translation>
    </message>
</context>
<context>
    <name>DirectionPage</name>
    <message>
        <source>Leave the plate where it is. Press Measure: the robot makes short moves along its tool X and Y (and looks at the spindle hole) while the camera follows the holes; their displacement gives the camera&apos;s angle to the tool frame.</source>
        <translation>Die Platte liegen lassen. Messen drücken: Der Roboter fährt kurze Strecken entlang seiner Werkzeug-X- und -Y-Achse (und blickt auf die Spindelbohrung), während die Kamera den Bohrungen folgt; ihre Verschiebung ergibt den Winkel der Kamera zum Werkzeug-Koordinatensystem.</translation>
    </message>
    <message>
        <source>Measure moves</source>
        <translation>Fahrten messen</translation>
    </message>
    <message>
        <source>&lt;i&gt;No moves measured yet.&lt;/i&gt;</source>
        <translation>&lt;i&gt;Noch keine Fahrten gemessen.&lt;/i&gt;</translation>
    </message>
    <message>
        <source>Move</source>
        <translation>Fahrt</translation>
    </message>
    <message>
        <source>robot dX mm</source>
        <translation>Roboter dX mm</translation>
    </message>
    <message>
        <source>robot dY mm</source>
        <translation>Roboter dY mm</translation>
    </message>
    <message>
        <source>Hole</source>
        <translation>Bohrung</translation>
    </message>
    <message>
        <source>seen dX mm</source>
        <translation>gesehen dX mm</translation>
    </message>
    <message>
        <source>seen dY mm</source>
        <translation>gesehen dY mm</translation>
    </message>
    <message>
        <source>residual mm</source>
        <translation>Residuum mm</translation>
    </message>
    <message>
        <source>length err mm</source>
        <translation>Längenfehler mm</translation>
    </message>
    <message>
        <source>&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Camera angle&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1 &amp;plusmn; %2 deg&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Plate moves only (paper)&lt;/td&gt;&lt;td&gt;%3 &amp;plusmn; %4 deg&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Scale check |seen| / |moved|&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Residual RMS / worst length error&lt;/td&gt;&lt;td&gt;%6 mm / %7 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Moves&lt;/td&gt;&lt;td&gt;%8%9&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Kamerawinkel&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1 &amp;plusmn; %2 deg&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Nur Plattenfahrten (Paper)&lt;/td&gt;&lt;td&gt;%3 &amp;plusmn; %4 deg&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Maßstabsprüfung |gesehen| / |gefahren|&lt;/td&gt;&lt;td&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Residuum RMS / größter Längenfehler&lt;/td&gt;&lt;td&gt;%6 mm / %7 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Fahrten&lt;/td&gt;&lt;td&gt;%8%9&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
    <message>
        <source> (including the spindle-hole sighting)</source>
        <translation> (einschließlich Anvisieren der Spindelbohrung)</translation>
    </message>
</context>
<context>
    <name>ExportPage</name>
    <message>
        <source>Choose the frame and the robot&apos;s format, then press Write to robot: the corrected base is checked against the plausibility limits, you confirm the old and the new value, it is written to BASE_DATA[n], read back and compared. Or copy or save the text for the robot program.</source>
        <translation>Rahmen und Format des Roboters wählen, dann In Roboter schreiben drücken: Die korrigierte Basis wird gegen die Plausibilitätsgrenzen geprüft, Sie bestätigen den alten und den neuen Wert, sie wird in BASE_DATA[n] geschrieben, zurückgelesen und verglichen. Oder den Text für das Roboterprogramm kopieren oder speichern.</translation>
    </message>
    <message>
        <source>Write to robot</source>
        <translation>In Roboter schreiben</translation>
    </message>
    <message>
        <source>Frame:</source>
        <translation>Rahmen:</translation>
    </message>
    <message>
        <source>no frame of this session yet</source>
        <translation>noch kein Rahmen dieser Sitzung</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>Format:</translation>
    </message>
    <message>
        <source>Copy</source>
        <translation>Kopieren</translation>
    </message>
    <message>
        <source>Save to file...</source>
        <translation>In Datei speichern...</translation>
    </message>
    <message>
        <source>Complete the base detection of this session (step 4) first.</source>
        <translation>Zuerst die Basiserkennung dieser Sitzung (Schritt 4) abschließen.</translation>
    </message>
    <message>
        <source>&lt;i&gt;No frame of this session yet: run the base detection (step 4).&lt;/i&gt;</source>
        <translation>&lt;i&gt;Noch kein Rahmen dieser Sitzung: Basiserkennung (Schritt 4) ausführen.&lt;/i&gt;</translation>
    </message>
    <message>
        <source>Copied the %1 text of %2 to the clipboard.</source>
        <translation>Der %1-Text von %2 wurde in die Zwischenablage kopiert.</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>No frame of this session to write yet.</source>
        <translation>Noch kein Rahmen dieser Sitzung zum Schreiben.</translation>
    </message>
    <message>
        <source>Cannot export in this format: %1</source>
        <translation>Export in diesem Format nicht möglich: %1</translation>
    </message>
    <message>
        <source>Save export</source>
        <translation>Export speichern</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>%1 konnte nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Saved to %1.</source>
        <translation>Gespeichert in %1.</translation>
    </message>
    <message>
        <source>&lt;p style=&apos;color:#2e7d32&apos;&gt;&lt;b&gt;Saved&lt;/b&gt; to %1 (%2).&lt;/p&gt;</source>
        <translation>&lt;p style=&apos;color:#2e7d32&apos;&gt;&lt;b&gt;Gespeichert&lt;/b&gt; in %1 (%2).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p style=&apos;color:#c62828&apos;&gt;&lt;b&gt;Not written:&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation>&lt;p style=&apos;color:#c62828&apos;&gt;&lt;b&gt;Nicht geschrieben:&lt;/b&gt; %1&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p style=&apos;color:#2e7d32&apos;&gt;&lt;b&gt;Written and verified.&lt;/b&gt; %1&lt;/p&gt;&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;before&lt;/td&gt;&lt;td&gt;X %2 Y %3 Z %4 A %5 B %6 C %7&lt;/td&gt;&lt;/tr&gt;</source>
        <translation>&lt;p style=&apos;color:#2e7d32&apos;&gt;&lt;b&gt;Geschrieben und geprüft.&lt;/b&gt; %1&lt;/p&gt;&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;vorher&lt;/td&gt;&lt;td&gt;X %2 Y %3 Z %4 A %5 B %6 C %7&lt;/td&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>&lt;tr&gt;&lt;td&gt;sent&lt;/td&gt;&lt;td&gt;X %1 Y %2 Z %3 A %4 B %5 C %6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;read back&lt;/td&gt;&lt;td&gt;X %7 Y %8 Z %9 A %10 B %11 C %12&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;%13</source>
        <translation>&lt;tr&gt;&lt;td&gt;gesendet&lt;/td&gt;&lt;td&gt;X %1 Y %2 Z %3 A %4 B %5 C %6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;zurückgelesen&lt;/td&gt;&lt;td&gt;X %7 Y %8 Z %9 A %10 B %11 C %12&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;%13</translation>
    </message>
    <message>
        <source>&lt;p style=&apos;color:#6a1b9a&apos;&gt;The plausibility gate was overridden by an engineer (recorded).&lt;/p&gt;</source>
        <translation>&lt;p style=&apos;color:#6a1b9a&apos;&gt;Die Plausibilitätsprüfung wurde von einem Ingenieur übersteuert (protokolliert).&lt;/p&gt;</translation>
    </message>
    <message>
        <source>least squares</source>
        <translation>Ausgleichsrechnung</translation>
    </message>
    <message>
        <source>direct</source>
        <translation>direkt</translation>
    </message>
    <message>
        <source>two-hole</source>
        <translation>Zweiloch</translation>
    </message>
    <message>
        <source>run %1: %2 (%3)</source>
        <translation>Lauf %1: %2 (%3)</translation>
    </message>
    <message>
        <source>Write every zone...</source>
        <translation>Alle Zonen schreiben...</translation>
    </message>
    <message>
        <source>Writes the newest frame of every compensation zone to its own BASE_DATA[n]: each zone&apos;s old and new value is confirmed, one sign-off names every zone and base, then each is written and read back.</source>
        <translation>Schreibt den neuesten Rahmen jeder Kompensationszone in ihr eigenes BASE_DATA[n]: Alter und neuer Wert jeder Zone werden bestätigt, eine Freigabe nennt jede Zone und Basis, dann wird jede geschrieben und zurückgelesen.</translation>
    </message>
    <message>
        <source>&lt;p style=&apos;color:#2e7d32&apos;&gt;&lt;b&gt;Every zone written and verified.&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation>&lt;p style=&apos;color:#2e7d32&apos;&gt;&lt;b&gt;Alle Zonen geschrieben und geprüft.&lt;/b&gt; %1&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p style=&apos;color:#c62828&apos;&gt;&lt;b&gt;Not every zone was written:&lt;/b&gt; %1&lt;/p&gt;</source>
        <translation>&lt;p style=&apos;color:#c62828&apos;&gt;&lt;b&gt;Nicht alle Zonen wurden geschrieben:&lt;/b&gt; %1&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;tr&gt;&lt;td colspan=&apos;7&apos;&gt;&lt;b&gt;Zone %1: BASE_DATA[%2]&lt;/b&gt;%3&lt;/td&gt;&lt;/tr&gt;</source>
        <translation>&lt;tr&gt;&lt;td colspan=&apos;7&apos;&gt;&lt;b&gt;Zone %1: BASE_DATA[%2]&lt;/b&gt;%3&lt;/td&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source> - &lt;i&gt;not written&lt;/i&gt;</source>
        <translation> - &lt;i&gt;nicht geschrieben&lt;/i&gt;</translation>
    </message>
    <message>
        <source>before</source>
        <translation>vorher</translation>
    </message>
    <message>
        <source>sent</source>
        <translation>gesendet</translation>
    </message>
    <message>
        <source>read back</source>
        <translation>zurückgelesen</translation>
    </message>
    <message>
        <source>three-hole</source>
        <translation>Dreiloch</translation>
    </message>
    <message>
        <source>&lt;table cellpadding=&apos;1&apos; cellspacing=&apos;0&apos;&gt;&lt;tr&gt;&lt;th&gt;&lt;/th&gt;&lt;th&gt;X&lt;/th&gt;&lt;th&gt;Y&lt;/th&gt;&lt;th&gt;Z mm&lt;/th&gt;&lt;th&gt;A&lt;/th&gt;&lt;th&gt;B&lt;/th&gt;&lt;th&gt;C deg&lt;/th&gt;&lt;/tr&gt;</source>
        <translation>&lt;table cellpadding=&apos;1&apos; cellspacing=&apos;0&apos;&gt;&lt;tr&gt;&lt;th&gt;&lt;/th&gt;&lt;th&gt;X&lt;/th&gt;&lt;th&gt;Y&lt;/th&gt;&lt;th&gt;Z mm&lt;/th&gt;&lt;th&gt;A&lt;/th&gt;&lt;th&gt;B&lt;/th&gt;&lt;th&gt;C deg&lt;/th&gt;&lt;/tr&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;Frame to export:&lt;/b&gt; %1&lt;br&gt;session %2, stored %3, result %4&lt;/p&gt;&lt;p&gt;&lt;b&gt;Verdict of this frame:&lt;/b&gt; %5&lt;/p&gt;&lt;p&gt;&lt;b&gt;Correction C&lt;/b&gt;&lt;br&gt;X %6 &amp;nbsp;Y %7 &amp;nbsp;Z %8 mm&lt;br&gt;A %9 &amp;nbsp;B %10 &amp;nbsp;C %11 deg&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;Zu exportierender Rahmen:&lt;/b&gt; %1&lt;br&gt;Sitzung %2, gespeichert %3, Ergebnis %4&lt;/p&gt;&lt;p&gt;&lt;b&gt;Bewertung dieses Rahmens:&lt;/b&gt; %5&lt;/p&gt;&lt;p&gt;&lt;b&gt;Korrektur C&lt;/b&gt;&lt;br&gt;X %6 &amp;nbsp;Y %7 &amp;nbsp;Z %8 mm&lt;br&gt;A %9 &amp;nbsp;B %10 &amp;nbsp;C %11 deg&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;BASE_DATA[%1]&lt;/b&gt; (corrected base = C * nominal base)&lt;br&gt;X %2 &amp;nbsp;Y %3 &amp;nbsp;Z %4 mm&lt;br&gt;A %5 &amp;nbsp;B %6 &amp;nbsp;C %7 deg&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;BASE_DATA[%1]&lt;/b&gt; (korrigierte Basis = C * Nennbasis)&lt;br&gt;X %2 &amp;nbsp;Y %3 &amp;nbsp;Z %4 mm&lt;br&gt;A %5 &amp;nbsp;B %6 &amp;nbsp;C %7 deg&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Finish session and write the &amp;report (PDF)...</source>
        <translation>Sitzung abschließen und Bericht (&amp;PDF) schreiben...</translation>
    </message>
    <message>
        <source>The session is complete. Finishing it closes its file (nothing can be added to it afterwards) and writes its report: every step, the frame exported, the audit log and the file&apos;s SHA-256.</source>
        <translation>Die Sitzung ist vollständig. Abschließen schließt ihre Datei (danach kann nichts mehr hinzugefügt werden) und schreibt ihren Bericht: jeden Schritt, den exportierten Rahmen, das Prüfprotokoll und den SHA-256 der Datei.</translation>
    </message>
    <message>
        <source>To finish the session and write its report, first save the frame to a file or write it to the robot.</source>
        <translation>Um die Sitzung abzuschließen und ihren Bericht zu schreiben, speichern Sie zuerst den Rahmen in eine Datei oder schreiben Sie ihn in den Roboter.</translation>
    </message>
</context>
<context>
    <name>LaserPage</name>
    <message>
        <source>Press Measure and place each gauge block under the laser spot when asked (remove it when asked). The readings against the block heights give the beam angle; then the laser is zeroed at the safety height over the plate.</source>
        <translation>Messen drücken und jedes Endmaß auf Aufforderung unter den Laserpunkt legen bzw. entfernen. Die Messwerte gegen die Endmaßhöhen ergeben den Strahlwinkel; dann wird der Laser in Sicherheitshöhe genullt.</translation>
    </message>
    <message>
        <source>Measure gauges and zero</source>
        <translation>Endmaße messen und nullen</translation>
    </message>
    <message>
        <source>Laser: no reading yet</source>
        <translation>Laser: noch kein Messwert</translation>
    </message>
    <message>
        <source>Gauge mm</source>
        <translation>Endmaß mm</translation>
    </message>
    <message>
        <source>Reading mm</source>
        <translation>Messwert mm</translation>
    </message>
    <message>
        <source>&lt;i&gt;No gauge series measured yet.&lt;/i&gt;</source>
        <translation>&lt;i&gt;Noch keine Endmaßreihe gemessen.&lt;/i&gt;</translation>
    </message>
    <message>
        <source>Laser: %1 mm (reading %2)</source>
        <translation>Laser: %1 mm (Messwert %2)</translation>
    </message>
    <message>
        <source>Fit residual µm</source>
        <translation>Residuum µm</translation>
    </message>
    <message>
        <source>&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Beam angle&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1 &amp;plusmn; %2 deg&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Slope / intercept&lt;/td&gt;&lt;td&gt;%3 / %4 mm (reading sign %5)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Fit RMS&lt;/td&gt;&lt;td&gt;%6 µm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Laser zero s_z0&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%7 &amp;plusmn; %8 mm (%9 readings, one reading &amp;sigma; %10 mm, at %11 mm)&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;&lt;p&gt;Laser calibration: %12&lt;br&gt;Laser zero: %13&lt;/p&gt;</source>
        <translation>&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Strahlwinkel&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1 &amp;plusmn; %2 deg&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Steigung / Abschnitt&lt;/td&gt;&lt;td&gt;%3 / %4 mm (Vorzeichen %5)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Anpassung RMS&lt;/td&gt;&lt;td&gt;%6 µm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Nullpunkt s_z0&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%7 &amp;plusmn; %8 mm (%9 Messwerte, einzeln &amp;sigma; %10 mm, bei %11 mm)&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;&lt;p&gt;Laserkalibrierung: %12&lt;br&gt;Laser-Nullabgleich: %13&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>MotionDialog</name>
    <message>
        <source>Confirm robot motion</source>
        <translation>Roboterbewegung bestätigen</translation>
    </message>
    <message>
        <source>&lt;b&gt;The robot is about to move:&lt;/b&gt; %1&lt;br&gt;Velocity %2 mm/s, longest straight segment %3 mm. Keep clear of the robot and check the path is free.</source>
        <translation>&lt;b&gt;Der Roboter fährt gleich:&lt;/b&gt; %1&lt;br&gt;Geschwindigkeit %2 mm/s, längstes gerades Segment %3 mm. Abstand zum Roboter halten und prüfen, dass der Weg frei ist.</translation>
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
        <source>now</source>
        <translation>jetzt</translation>
    </message>
    <message>
        <source>target %1</source>
        <translation>Ziel %1</translation>
    </message>
    <message>
        <source>VIRTUAL CELL: confirm every motion of this step automatically</source>
        <translation>VIRTUELLE ZELLE: jede Bewegung dieses Schritts automatisch bestätigen</translation>
    </message>
    <message>
        <source>&amp;Move</source>
        <translation>&amp;Fahren</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Abbrechen</translation>
    </message>
    <message>
        <source>Manual action</source>
        <translation>Manuelle Handlung</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;br&gt;&lt;i&gt;Virtual cell: OK places or removes the simulated gauge block.&lt;/i&gt;</source>
        <translation>&lt;br&gt;&lt;br&gt;&lt;i&gt;Virtuelle Zelle: OK legt das simulierte Endmaß auf oder entfernt es.&lt;/i&gt;</translation>
    </message>
</context>
<context>
    <name>PositionPage</name>
    <message>
        <source>Put the calibration plate in its fixture. Press Capture: the robot moves to the taught plate pose (spindle over the plate&apos;s centre hole, pressure foot at the safety height), the camera finds the plate holes P1..P5 and the pixel scale and spindle position are computed.</source>
        <translation>Die Kalibrierplatte in ihre Aufnahme legen. Aufnehmen drücken: Der Roboter fährt in die geteachte Plattenpose (Spindel über der Mittelbohrung der Platte, Andruckfuß in Sicherheitshöhe), die Kamera findet die Plattenbohrungen P1..P5, und Pixelmaßstab und Spindelposition werden berechnet.</translation>
    </message>
    <message>
        <source>Capture plate image</source>
        <translation>Plattenbild aufnehmen</translation>
    </message>
    <message>
        <source>&lt;i&gt;Live camera image. No capture yet.&lt;/i&gt;</source>
        <translation>&lt;i&gt;Livebild der Kamera. Noch keine Aufnahme.&lt;/i&gt;</translation>
    </message>
    <message>
        <source>Hole</source>
        <translation>Bohrung</translation>
    </message>
    <message>
        <source>u px</source>
        <translation>u px</translation>
    </message>
    <message>
        <source>v px</source>
        <translation>v px</translation>
    </message>
    <message>
        <source>fit residual px</source>
        <translation>Residuum px</translation>
    </message>
    <message>
        <source>residual mm</source>
        <translation>Residuum mm</translation>
    </message>
    <message>
        <source>sigma px</source>
        <translation>Sigma px</translation>
    </message>
    <message>
        <source>&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Pixel scale&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1 &amp;plusmn; %2 px/mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Spindle position&lt;/b&gt; (visual frame)&lt;/td&gt;&lt;td&gt;X %3 &amp;nbsp;Y %4 mm &amp;plusmn; %5 mm (image fit)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Spindle by the paper&apos;s eq. 1&lt;/td&gt;&lt;td&gt;X %6 &amp;nbsp;Y %7 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Plate rotation in view&lt;/td&gt;&lt;td&gt;%8 deg&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Fit RMS&lt;/td&gt;&lt;td&gt;%9 mm (scale pairs %10 px)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Holes identified&lt;/td&gt;&lt;td&gt;%11 of %12&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation>&lt;table cellpadding=&apos;3&apos;&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Pixelmaßstab&lt;/b&gt;&lt;/td&gt;&lt;td&gt;%1 &amp;plusmn; %2 px/mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;&lt;b&gt;Spindelposition&lt;/b&gt; (visueller Rahmen)&lt;/td&gt;&lt;td&gt;X %3 &amp;nbsp;Y %4 mm &amp;plusmn; %5 mm (Bildanpassung)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Spindel nach Gl. 1 des Papers&lt;/td&gt;&lt;td&gt;X %6 &amp;nbsp;Y %7 mm&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Plattendrehung im Bild&lt;/td&gt;&lt;td&gt;%8 deg&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Anpassung RMS&lt;/td&gt;&lt;td&gt;%9 mm (Maßstabspaare %10 px)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;Bohrungen erkannt&lt;/td&gt;&lt;td&gt;%11 von %12&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
    <message>
        <source>not found</source>
        <translation>nicht gefunden</translation>
    </message>
</context>
<context>
    <name>SetupPicture</name>
    <message>
        <source>Set-up of this step</source>
        <translation>Aufbau dieses Schritts</translation>
    </message>
    <message>
        <source>calibration plate P1..P5</source>
        <translation>Kalibrierplatte P1..P5</translation>
    </message>
    <message>
        <source>tool
X, Y</source>
        <translation>Werkzeug
X, Y</translation>
    </message>
    <message>
        <source>spindle over centre hole, foot at safety height</source>
        <translation>Spindel über Mittelbohrung, Fuß in Sicherheitshöhe</translation>
    </message>
    <message>
        <source>gauge block</source>
        <translation>Endmaß</translation>
    </message>
    <message>
        <source>heights 0..70 mm</source>
        <translation>Höhen 0..70 mm</translation>
    </message>
    <message>
        <source>workpiece with datum holes P1..P4</source>
        <translation>Werkstück mit Bezugsbohrungen P1..P4</translation>
    </message>
    <message>
        <source>robot
controller</source>
        <translation>Roboter-
steuerung</translation>
    </message>
    <message>
        <source>BASE_DATA[n]
X Y Z A B C</source>
        <translation>BASE_DATA[n]
X Y Z A B C</translation>
    </message>
    <message>
        <source>write</source>
        <translation>schreiben</translation>
    </message>
    <message>
        <source>read back and compared</source>
        <translation>zurückgelesen und verglichen</translation>
    </message>
    <message>
        <source>camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>laser</source>
        <translation>Laser</translation>
    </message>
</context>
<context>
    <name>StepPage</name>
    <message>
        <source>Cancel step</source>
        <translation>Schritt abbrechen</translation>
    </message>
    <message>
        <source>Accept anyway (engineer)</source>
        <translation>Trotzdem annehmen (Ingenieur)</translation>
    </message>
    <message>
        <source>Return to start pose</source>
        <translation>Zur Startpose zurück</translation>
    </message>
    <message>
        <source>%1 (Ctrl+M)</source>
        <translation>%1 (Strg+M)</translation>
    </message>
    <message>
        <source>%1 Press &quot;%2&quot; to repeat the step.</source>
        <translation>%1 „%2“ drücken, um den Schritt zu wiederholen.</translation>
    </message>
    <message>
        <source>Accepted by engineer %1: %2</source>
        <translation>Angenommen von Ingenieur %1: %2</translation>
    </message>
    <message>
        <source>The step is running.</source>
        <translation>Der Schritt läuft.</translation>
    </message>
    <message>
        <source>Measure this step first (%1).</source>
        <translation>Diesen Schritt zuerst messen (%1).</translation>
    </message>
    <message>
        <source>The result is red: repeat the step, or an engineer accepts it anyway.</source>
        <translation>Das Ergebnis ist rot: Schritt wiederholen, oder ein Ingenieur nimmt es trotzdem an.</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#666&apos;&gt;No result yet.&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#666&apos;&gt;Noch kein Ergebnis.&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Verdict:&lt;/b&gt; </source>
        <translation>&lt;b&gt;Bewertung:&lt;/b&gt; </translation>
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
        <source> &amp;nbsp;all checks within their limits</source>
        <translation> &amp;nbsp;alle Prüfungen innerhalb ihrer Grenzen</translation>
    </message>
</context>
<context>
    <name>TestDevicesDialog</name>
    <message>
        <source>Test devices</source>
        <translation>Geräte testen</translation>
    </message>
    <message>
        <source>Each device of the cell is read once, as at the start of a session. Nothing is moved or written.</source>
        <translation>Jedes Gerät der Zelle wird einmal gelesen, wie beim Start einer Sitzung. Es wird nichts bewegt oder geschrieben.</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Gerät</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Prüfung</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>What to do</source>
        <translation>Was zu tun ist</translation>
    </message>
    <message>
        <source>&amp;Test again</source>
        <translation>Erneut &amp;testen</translation>
    </message>
    <message>
        <source>Reading the devices...</source>
        <translation>Geräte werden gelesen...</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;&lt;b&gt;The cell could not be connected:&lt;/b&gt; %1&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;&lt;b&gt;Die Zelle konnte nicht verbunden werden:&lt;/b&gt; %1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;&lt;b&gt;%1 check(s) failed&lt;/b&gt;: a session cannot start until they pass.&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;&lt;b&gt;%1 Prüfung(en) fehlgeschlagen&lt;/b&gt;: Eine Sitzung kann erst starten, wenn sie bestanden sind.&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#8a5a00&apos;&gt;&lt;b&gt;All devices answered&lt;/b&gt;; %1 note(s) to look at before the robot moves.&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#8a5a00&apos;&gt;&lt;b&gt;Alle Geräte haben geantwortet&lt;/b&gt;; %1 Hinweis(e) vor der ersten Roboterbewegung ansehen.&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#2e7d32&apos;&gt;&lt;b&gt;All devices answered as the cell configuration expects.&lt;/b&gt;&lt;/span&gt;</source>
        <translation>&lt;span style=&apos;color:#2e7d32&apos;&gt;&lt;b&gt;Alle Geräte haben wie in der Zellenkonfiguration erwartet geantwortet.&lt;/b&gt;&lt;/span&gt;</translation>
    </message>
</context>
<context>
    <name>Wizard</name>
    <message>
        <source>Connecting the cell and creating the session...</source>
        <translation>Zelle wird verbunden und Sitzung angelegt...</translation>
    </message>
    <message>
        <source>Head check of %1: connecting and measuring...</source>
        <translation>Kopfprüfung von %1: Verbinden und Messen...</translation>
    </message>
    <message>
        <source>Connecting the cell and opening %1...</source>
        <translation>Zelle wird verbunden und %1 geöffnet...</translation>
    </message>
    <message>
        <source>Wait until the %1 has finished.</source>
        <translation>Warten, bis %1 abgeschlossen ist.</translation>
    </message>
    <message>
        <source>Re-measuring %1...</source>
        <translation>%1 wird nachgemessen...</translation>
    </message>
    <message>
        <source>Re-solving the frames...</source>
        <translation>Rahmen werden neu berechnet...</translation>
    </message>
    <message>
        <source>Sign the robot write</source>
        <translation>Schreiben in den Roboter freigeben</translation>
    </message>
    <message>
        <source>I sign the writing of BASE_DATA[%1] = {%2} (%3 verdict) to %4.</source>
        <translation>Ich gebe das Schreiben von BASE_DATA[%1] = {%2} (Bewertung %3) auf %4 frei.</translation>
    </message>
    <message>
        <source>Not signed: %1</source>
        <translation>Nicht freigegeben: %1</translation>
    </message>
    <message>
        <source>The session could not start: %1</source>
        <translation>Die Sitzung konnte nicht starten: %1</translation>
    </message>
    <message>
        <source>Running the %1...</source>
        <translation>%1 läuft...</translation>
    </message>
    <message>
        <source>The robot stopped at X %1 Y %2 Z %3 A %4 B %5 C %6, %7 mm and %8 deg from where the step started. Return to start pose moves it back (you confirm the motion).</source>
        <translation>Der Roboter hat bei X %1 Y %2 Z %3 A %4 B %5 C %6 angehalten, %7 mm und %8 deg von der Pose beim Start des Schritts entfernt. Zur Startpose zurück fährt ihn zurück (Sie bestätigen die Bewegung).</translation>
    </message>
    <message>
        <source>The robot is back at the pose where the step started.</source>
        <translation>Der Roboter steht wieder in der Pose, in der der Schritt begann.</translation>
    </message>
    <message>
        <source>Head check not done: %1</source>
        <translation>Kopfprüfung nicht durchgeführt: %1</translation>
    </message>
    <message>
        <source>Stored in %1.</source>
        <translation>Gespeichert in %1.</translation>
    </message>
    <message>
        <source>Not recorded in the session: %1</source>
        <translation>Nicht in der Sitzung protokolliert: %1</translation>
    </message>
    <message>
        <source>Starting the %1...</source>
        <translation>%1 wird gestartet...</translation>
    </message>
    <message>
        <source>Returning to the step&apos;s start pose...</source>
        <translation>Fahrt zurück zur Startpose des Schritts...</translation>
    </message>
    <message>
        <source>Out of date: an earlier step was repeated. Run this step again.</source>
        <translation>Veraltet: Ein früherer Schritt wurde wiederholt. Diesen Schritt erneut ausführen.</translation>
    </message>
    <message>
        <source>The head calibration changed: measure the datum holes again.</source>
        <translation>Die Kopfkalibrierung hat sich geändert: Bezugsbohrungen erneut messen.</translation>
    </message>
    <message>
        <source>Start a new session or resume one first.</source>
        <translation>Zuerst eine neue Sitzung starten oder eine fortsetzen.</translation>
    </message>
    <message>
        <source>Accept anyway (engineer)</source>
        <translation>Trotzdem annehmen (Ingenieur)</translation>
    </message>
    <message>
        <source>The result of %1 is %2, not green. Accepting it is recorded in the session&apos;s audit log with your name, role and reason.</source>
        <translation>Das Ergebnis von %1 ist %2, nicht grün. Die Annahme wird mit Ihrem Namen, Ihrer Rolle und der Begründung im Prüfprotokoll der Sitzung vermerkt.</translation>
    </message>
    <message>
        <source>Not accepted: %1</source>
        <translation>Nicht angenommen: %1</translation>
    </message>
    <message>
        <source>Reading BASE_DATA[%1] before asking you to confirm the write...</source>
        <translation>BASE_DATA[%1] wird gelesen, bevor Sie das Schreiben bestätigen...</translation>
    </message>
    <message>
        <source>Session %1: %2</source>
        <translation>Sitzung %1: %2</translation>
    </message>
    <message>
        <source>resumed</source>
        <translation>fortgesetzt</translation>
    </message>
    <message>
        <source>started</source>
        <translation>gestartet</translation>
    </message>
    <message>
        <source>Before the robot moves, look at: %1</source>
        <translation>Vor der ersten Roboterbewegung beachten: %1</translation>
    </message>
    <message>
        <source>%1 / %2, operator %3: %4</source>
        <translation>%1 / %2, Bediener %3: %4</translation>
    </message>
    <message>
        <source>zone %1: BASE_DATA[%2] = {%3} (%4)</source>
        <translation>Zone %1: BASE_DATA[%2] = {%3} (%4)</translation>
    </message>
    <message>
        <source>Sign the robot write of every zone</source>
        <translation>Schreiben aller Zonen in den Roboter freigeben</translation>
    </message>
    <message>
        <source>I sign the writing of every zone&apos;s base to %1:&lt;br&gt;%2</source>
        <translation>Ich gebe das Schreiben der Basis jeder Zone auf %1 frei:&lt;br&gt;%2</translation>
    </message>
    <message>
        <source>Reading every zone&apos;s BASE_DATA[n] before asking you to confirm...</source>
        <translation>BASE_DATA[n] jeder Zone wird gelesen, bevor Sie bestätigen...</translation>
    </message>
    <message>
        <source>Finishing the session and closing its file...</source>
        <translation>Die Sitzung wird abgeschlossen und ihre Datei geschlossen...</translation>
    </message>
    <message>
        <source>The session was not finished: %1</source>
        <translation>Die Sitzung wurde nicht abgeschlossen: %1</translation>
    </message>
    <message>
        <source>Session %1 finished: its file is closed.</source>
        <translation>Sitzung %1 abgeschlossen: ihre Datei ist geschlossen.</translation>
    </message>
    <message>
        <source>Report written to %1 (%2 pages; SHA-256 of the session file %3).</source>
        <translation>Bericht geschrieben nach %1 (%2 Seiten; SHA-256 der Sitzungsdatei %3).</translation>
    </message>
    <message>
        <source>The report was not written: %1 Write it from the review (Report (PDF)...).</source>
        <translation>Der Bericht wurde nicht geschrieben: %1 Schreiben Sie ihn aus der Auswertung (Bericht (PDF)...).</translation>
    </message>
</context>
<context>
    <name>WorkflowController</name>
    <message>
        <source>position calibration</source>
        <translation>Positionskalibrierung</translation>
    </message>
    <message>
        <source>direction calibration</source>
        <translation>Richtungskalibrierung</translation>
    </message>
    <message>
        <source>laser calibration and zero</source>
        <translation>Laserkalibrierung und Laser-Nullabgleich</translation>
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
        <source>export</source>
        <translation>Export</translation>
    </message>
</context>
<context>
    <name>WorkflowWorker</name>
    <message>
        <source>moving: %1</source>
        <translation>Fahrt: %1</translation>
    </message>
    <message>
        <source>spindle axis</source>
        <translation>Spindelachse</translation>
    </message>
    <message>
        <source>datum hole %1 measured (%2 of %3): centre (%4, %5) px, laser %6 mm</source>
        <translation>Bezugsbohrung %1 gemessen (%2 von %3): Mitte (%4, %5) px, Laser %6 mm</translation>
    </message>
    <message>
        <source>BASE_DATA[%1] written to %2 and read back (difference %3 mm / %4 deg).</source>
        <translation>BASE_DATA[%1] auf %2 geschrieben und zurückgelesen (Abweichung %3 mm / %4 deg).</translation>
    </message>
    <message>
        <source>zone &apos;%1&apos; BASE_DATA[%2]</source>
        <translation>Zone &apos;%1&apos; BASE_DATA[%2]</translation>
    </message>
    <message>
        <source>Every zone written to %1 and read back: %2.</source>
        <translation>Alle Zonen auf %1 geschrieben und zurückgelesen: %2.</translation>
    </message>
    <message>
        <source>helper heartbeat</source>
        <translation>Heartbeat des Hilfsprogramms</translation>
    </message>
    <message>
        <source>no helper heartbeat</source>
        <translation>kein Heartbeat des Hilfsprogramms</translation>
    </message>
    <message>
        <source>%1, override %2 %</source>
        <translation>%1, Override %2 %</translation>
    </message>
    <message>
        <source>, drives off</source>
        <translation>, Antriebe aus</translation>
    </message>
    <message>
        <source>, stop message</source>
        <translation>, Stoppmeldung</translation>
    </message>
    <message>
        <source>, helper running</source>
        <translation>, Hilfsprogramm läuft</translation>
    </message>
    <message>
        <source>, no helper heartbeat</source>
        <translation>, kein Heartbeat des Hilfsprogramms</translation>
    </message>
    <message>
        <source>Live view: %1</source>
        <translation>Livebild: %1</translation>
    </message>
    <message>
        <source>The robot made no further motion.</source>
        <translation>Der Roboter hat keine weitere Bewegung ausgeführt.</translation>
    </message>
    <message>
        <source>The application is closing.</source>
        <translation>Die Anwendung wird beendet.</translation>
    </message>
    <message>
        <source>The step was cancelled by the operator.</source>
        <translation>Der Schritt wurde vom Bediener abgebrochen.</translation>
    </message>
    <message>
        <source>The step was cancelled: the operator did not confirm &quot;%s&quot;.</source>
        <translation>Der Schritt wurde abgebrochen: Der Bediener hat „%s“ nicht bestätigt.</translation>
    </message>
    <message>
        <source>Robot, camera and laser must be all &quot;virtual&quot; (the simulated cell) or all real device addresses; mixing them is not supported.</source>
        <translation>Roboter, Kamera und Laser müssen entweder alle &quot;virtual&quot; (die simulierte Zelle) oder alle reale Geräteadressen sein; eine Mischung wird nicht unterstützt.</translation>
    </message>
    <message>
        <source>Check File &gt; Settings &gt; Devices.</source>
        <translation>Datei &gt; Einstellungen &gt; Geräte prüfen.</translation>
    </message>
    <message>
        <source>The virtual cell&apos;s scenario %s: %s. Check File &gt; Settings or the scenario.</source>
        <translation>Szenario der virtuellen Zelle %s: %s. Datei &gt; Einstellungen oder das Szenario prüfen.</translation>
    </message>
    <message>
        <source>The virtual cell&apos;s zones: %s. Check File &gt; Settings &gt; Files (Virtual cell zones) or the file.</source>
        <translation>Zonen der virtuellen Zelle: %s. Datei &gt; Einstellungen &gt; Dateien (Zonen der virtuellen Zelle) oder die Datei prüfen.</translation>
    </message>
    <message>
        <source>Start a new session or resume one first: every measurement is stored in a session.</source>
        <translation>Zuerst eine neue Sitzung starten oder eine fortsetzen: Jede Messung wird in einer Sitzung gespeichert.</translation>
    </message>
    <message>
        <source>no session of cell &quot;%s&quot; in %s holds steps 1-3 to compare with. Calibrate the head (steps 1-3) in a session of this cell first.</source>
        <translation>keine Sitzung der Zelle „%s“ in %s enthält die Schritte 1-3 zum Vergleich. Zuerst den Kopf in einer Sitzung dieser Zelle kalibrieren (Schritte 1-3).</translation>
    </message>
    <message>
        <source>Open a session first: every robot write is audited.</source>
        <translation>Zuerst eine Sitzung öffnen: Jedes Schreiben in den Roboter wird protokolliert.</translation>
    </message>
    <message>
        <source>No session is open, so nothing could be recorded.</source>
        <translation>Keine Sitzung ist geöffnet, daher konnte nichts protokolliert werden.</translation>
    </message>
    <message>
        <source>No session is open, so the sign-off was not recorded.</source>
        <translation>Keine Sitzung ist geöffnet, daher wurde die Freigabe nicht protokolliert.</translation>
    </message>
    <message>
        <source>The export was not of the open session, so it was not recorded.</source>
        <translation>Der Export gehörte nicht zur geöffneten Sitzung, daher wurde er nicht protokolliert.</translation>
    </message>
    <message>
        <source>no frame was computed</source>
        <translation>es wurde kein Rahmen berechnet</translation>
    </message>
    <message>
        <source>zone &apos;%s&apos;: %s</source>
        <translation>Zone &apos;%s&apos;: %s</translation>
    </message>
    <message>
        <source>No session is open, so there is nothing to finish.</source>
        <translation>Keine Sitzung ist geöffnet, es gibt nichts abzuschließen.</translation>
    </message>
</context>
<context>
    <name>WriteConfirmDialog</name>
    <message>
        <source>Confirm robot write</source>
        <translation>Schreiben in den Roboter bestätigen</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 on %2 is about to be changed.&lt;/b&gt; The robot program will use the new base at its next motion in this base. Name: %3.&lt;br&gt;Frame: %4</source>
        <translation>&lt;b&gt;%1 auf %2 wird gleich geändert.&lt;/b&gt; Das Roboterprogramm verwendet die neue Basis bei seiner nächsten Bewegung in dieser Basis. Name: %3.&lt;br&gt;Rahmen: %4</translation>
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
        <source>now (read back)</source>
        <translation>jetzt (zurückgelesen)</translation>
    </message>
    <message>
        <source>new</source>
        <translation>neu</translation>
    </message>
    <message>
        <source>Change: %1 mm, %2 deg.</source>
        <translation>Änderung: %1 mm, %2 deg.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Verdict of this frame:&lt;/b&gt; </source>
        <translation>&lt;b&gt;Bewertung dieses Rahmens:&lt;/b&gt; </translation>
    </message>
    <message>
        <source>&amp;Write %1</source>
        <translation>%1 &amp;schreiben</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Abbrechen</translation>
    </message>
</context>
</TS>
