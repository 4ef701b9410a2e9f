<?xml version='1.0' encoding='utf-8'?>
<!DOCTYPE TS>
<TS version="2.1" language="it_IT" sourcelanguage="en">
<context>
    <name>cicerone::app::MainWindow</name>
    <message>
        <location filename="../app/main_window.cpp" line="32" />
        <source>Cicerone</source>
        <translation>Cicerone</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="50" />
        <source>cursor %1, %2 m</source>
        <translation>cursore %1, %2 m</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="74" />
        <source>Lidar</source>
        <translation>Lidar</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="75" />
        <source>Camera</source>
        <translation>Telecamera</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="76" />
        <source>3D model</source>
        <translation>Modello 3D</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="77" />
        <source>Drive</source>
        <translation>Guida</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="87" />
        <source>&amp;Start</source>
        <translation>&amp;Avvia</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="89" />
        <source>Start or resume the session (Ctrl+R)</source>
        <translation>Avvia o riprendi la sessione (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="92" />
        <source>&amp;Pause</source>
        <translation>&amp;Pausa</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="99" />
        <source>S&amp;tep</source>
        <translation>&amp;Passo</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="101" />
        <source>Paused: advance to the next laser scan (Ctrl+T)</source>
        <translation>In pausa: avanza alla prossima scansione laser (Ctrl+T)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="104" />
        <source>St&amp;op</source>
        <translation>&amp;Ferma</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="105" />
        <source>End the session and close the source</source>
        <translation>Termina la sessione e chiudi la sorgente</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="111" />
        <location filename="../app/main_window.cpp" line="353" />
        <source>EMERGENCY STOP</source>
        <translation>ARRESTO DI EMERGENZA</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="115" />
        <source>Stops the robot at once and keeps it stopped until released (Space or Esc engages; click to release)</source>
        <translation>Ferma subito il robot e lo tiene fermo finché non viene rilasciato (Spazio o Esc lo attivano; clic per rilasciare)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="119" />
        <source>&amp;Fit map</source>
        <translation>&amp;Adatta mappa</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="132" />
        <source>Emergency stop engaged: the robot will not move until you release it.</source>
        <translation>Arresto di emergenza attivo: il robot non si muoverà finché non lo rilasci.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="134" />
        <source>Emergency stop released.</source>
        <translation>Arresto di emergenza rilasciato.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="140" />
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="141" />
        <source>&amp;Simulator</source>
        <translation>&amp;Simulatore</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="148" />
        <source>Open &amp;log…</source>
        <translation>Apri &amp;registrazione…</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="150" />
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="152" />
        <source>&amp;Session</source>
        <translation>&amp;Sessione</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="157" />
        <source>&amp;View</source>
        <translation>&amp;Vista</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="172" />
        <source>SLAM map</source>
        <translation>Mappa SLAM</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="173" />
        <source>Submap outlines</source>
        <translation>Contorni delle sottomappe</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="174" />
        <source>SLAM trajectory</source>
        <translation>Traiettoria SLAM</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="175" />
        <source>Loop closures</source>
        <translation>Chiusure di anello</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="176" />
        <source>Ground truth (simulator)</source>
        <translation>Riferimento reale (simulatore)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="178" />
        <source>Scan points by odometry</source>
        <translation>Punti delle scansioni da odometria</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="179" />
        <source>Odometry trajectory</source>
        <translation>Traiettoria odometrica</translation>
    </message>
    <message>
        <source>Scan points</source>
        <translation type="vanished">Punti delle scansioni</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation type="vanished">Traiettoria</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="182" />
        <source>&amp;Language</source>
        <translation>&amp;Lingua</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="186" />
        <source>&amp;Help</source>
        <translation>&amp;Aiuto</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="187" />
        <source>&amp;About Cicerone</source>
        <translation>&amp;Informazioni su Cicerone</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="188" />
        <source>About &amp;Qt</source>
        <translation>Informazioni su &amp;Qt</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="192" />
        <source>Session</source>
        <translation>Sessione</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="196" />
        <source> Speed </source>
        <translation> Velocità </translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="200" />
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="202" />
        <source>Simulation or playback speed relative to real time</source>
        <translation>Velocità della simulazione o della riproduzione rispetto al tempo reale</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="210" />
        <source>Safety</source>
        <translation>Sicurezza</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="254" />
        <source>Cannot open the simulator: %1</source>
        <translation>Impossibile aprire il simulatore: %1</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="263" />
        <source>Cannot open the log: %1</source>
        <translation>Impossibile aprire la registrazione: %1</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="267" />
        <source>%1 malformed lines skipped (see the log output)</source>
        <translation>%1 righe malformate saltate (vedi i messaggi)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="287" />
        <source>Open a CARMEN log</source>
        <translation>Apri una registrazione CARMEN</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="287" />
        <source>CARMEN logs (*.clf *.log *.gz *.bz2);;All files (*)</source>
        <translation>Registrazioni CARMEN (*.clf *.log *.gz *.bz2);;Tutti i file (*)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="318" />
        <source>laser %1 Hz · odometry %2 Hz · camera %3 Hz</source>
        <translation>laser %1 Hz · odometria %2 Hz · telecamera %3 Hz</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="323" />
        <source>mapping queue %1/%2, dropped %3</source>
        <translation>coda mappatura %1/%2, scartati %3</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="325" />
        <source> · SLAM %1 submaps, %2 loop closures, %3 ms/scan</source>
        <translation> · SLAM %1 sottomappe, %2 chiusure di anello, %3 ms/scansione</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="332" />
        <source>pose %1, %2 m, %3°  ·  cmd %4 m/s %5°/s  ·  t %6 s</source>
        <translation>posa %1, %2 m, %3°  ·  comando %4 m/s %5°/s  ·  t %6 s</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="353" />
        <source>RELEASE STOP</source>
        <translation>RILASCIA ARRESTO</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="387" />
        <source>About Cicerone</source>
        <translation>Informazioni su Cicerone</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="388" />
        <source>&lt;h3&gt;Cicerone %1&lt;/h3&gt;&lt;p&gt;Supervised robot mapping of cultural-heritage sites: the robot follows the curator, maps the site with its laser, and turns the walls into textured 3D models for exhibitions.&lt;/p&gt;&lt;p&gt;Built with Qt %2, VTK, Eigen.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Cicerone %1&lt;/h3&gt;&lt;p&gt;Mappatura robotica supervisionata dei siti del patrimonio culturale: il robot segue la curatrice, mappa il sito con il suo laser e trasforma le pareti in modelli 3D texturizzati per le mostre.&lt;/p&gt;&lt;p&gt;Realizzato con Qt %2, VTK, Eigen.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="396" />
        <source>Language</source>
        <translation>Lingua</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="397" />
        <source>The language will change the next time Cicerone starts.</source>
        <translation>La lingua cambierà al prossimo avvio di Cicerone.</translation>
    </message>
</context>
<context>
    <name>cicerone::widgets::CameraView</name>
    <message>
        <location filename="../widgets/camera_view.cpp" line="33" />
        <source>No camera images</source>
        <translation>Nessuna immagine dalla telecamera</translation>
    </message>
    <message>
        <location filename="../widgets/camera_view.cpp" line="42" />
        <source>%1 × %2  |  %3 Hz  |  t = %4 s</source>
        <translation>%1 × %2  |  %3 Hz  |  t = %4 s</translation>
    </message>
</context>
<context>
    <name>cicerone::widgets::LidarView</name>
    <message>
        <location filename="../widgets/lidar_view.cpp" line="15" />
        <source>Laser scan in the robot frame. Wheel: zoom, drag: pan, double-click: reset.</source>
        <translation>Scansione laser nel sistema del robot. Rotella: zoom, trascina: sposta, doppio clic: ripristina.</translation>
    </message>
    <message>
        <location filename="../widgets/lidar_view.cpp" line="118" />
        <source>%1 beams  |  scan %2 Hz  |  view %3 fps  |  t = %4 s</source>
        <translation>%1 raggi  |  scansioni %2 Hz  |  vista %3 fps  |  t = %4 s</translation>
    </message>
    <message>
        <location filename="../widgets/lidar_view.cpp" line="123" />
        <source>waiting for laser scans</source>
        <translation>in attesa di scansioni laser</translation>
    </message>
</context>
<context>
    <name>cicerone::widgets::MapCanvas</name>
    <message>
        <location filename="../widgets/map_canvas.cpp" line="37" />
        <source>Wheel: zoom about the cursor, drag: pan</source>
        <translation>Rotella: zoom attorno al cursore, trascina: sposta</translation>
    </message>
</context>
<context>
    <name>cicerone::widgets::TeleopPad</name>
    <message>
        <location filename="../widgets/teleop_pad.cpp" line="12" />
        <source>Forward (W or ↑)</source>
        <translation>Avanti (W o ↑)</translation>
    </message>
    <message>
        <location filename="../widgets/teleop_pad.cpp" line="13" />
        <source>Turn left (A or ←)</source>
        <translation>Gira a sinistra (A o ←)</translation>
    </message>
    <message>
        <location filename="../widgets/teleop_pad.cpp" line="14" />
        <source>Turn right (D or →)</source>
        <translation>Gira a destra (D o →)</translation>
    </message>
    <message>
        <location filename="../widgets/teleop_pad.cpp" line="15" />
        <source>Slow back (S or ↓)</source>
        <translation>Indietro piano (S o ↓)</translation>
    </message>
    <message>
        <location filename="../widgets/teleop_pad.cpp" line="16" />
        <source>Hold to drive</source>
        <translation>Tieni premuto per guidare</translation>
    </message>
</context>
</TS>