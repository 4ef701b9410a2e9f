<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it_IT" sourcelanguage="en">
<context>
    <name>cicerone::app::MainWindow</name>
    <message>
        <location filename="../app/main_window.cpp" line="35"/>
        <source>Cicerone</source>
        <translation>Cicerone</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="52"/>
        <source>Following person #%1.</source>
        <translation>Segue la persona n. %1.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="61"/>
        <source>cursor %1, %2 m</source>
        <translation>cursore %1, %2 m</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="85"/>
        <source>Lidar</source>
        <translation>Lidar</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="86"/>
        <source>Camera</source>
        <translation>Telecamera</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="87"/>
        <source>3D model</source>
        <translation>Modello 3D</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="88"/>
        <source>Drive</source>
        <translation>Guida</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="98"/>
        <source>&amp;Start</source>
        <translation>&amp;Avvia</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="100"/>
        <source>Start or resume the session (Ctrl+R)</source>
        <translation>Avvia o riprendi la sessione (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="103"/>
        <source>&amp;Pause</source>
        <translation>&amp;Pausa</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="110"/>
        <source>S&amp;tep</source>
        <translation>&amp;Passo</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="112"/>
        <source>Paused: advance to the next laser scan (Ctrl+T)</source>
        <translation>In pausa: avanza alla prossima scansione laser (Ctrl+T)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="115"/>
        <source>St&amp;op</source>
        <translation>&amp;Ferma</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="116"/>
        <source>End the session and close the source</source>
        <translation>Termina la sessione e chiudi la sorgente</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="122"/>
        <location filename="../app/main_window.cpp" line="454"/>
        <source>EMERGENCY STOP</source>
        <translation>ARRESTO DI EMERGENZA</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="126"/>
        <source>Stops the robot at once and keeps it stopped until released (Space or Esc engages; click to release)</source>
        <translation>Ferma subito il robot e lo tiene fermo finché non viene rilasciato (Spazio o Esc lo attivano; clic per rilasciare)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="130"/>
        <source>FOLLOW</source>
        <translation>SEGUI</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="133"/>
        <source>Follow the curator: the nearest moving person within 1 m in front of the robot, or the person you click in the lidar view (F). Driving by hand ends it.</source>
        <translation>Segue la curatrice: la persona in movimento più vicina entro 1 m davanti al robot, oppure la persona su cui si fa clic nella vista lidar (F). La guida manuale lo interrompe.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="138"/>
        <source>&amp;Fit map</source>
        <translation>&amp;Adatta mappa</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="151"/>
        <source>Emergency stop engaged: the robot will not move until you release it.</source>
        <translation>Arresto di emergenza attivo: il robot non si muoverà finché non lo rilasci.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="153"/>
        <source>Emergency stop released.</source>
        <translation>Arresto di emergenza rilasciato.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="161"/>
        <source>FOLLOW on: walk in front of the robot, within 1 m.</source>
        <translation>SEGUI attivo: camminate davanti al robot, entro 1 m.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="162"/>
        <source>FOLLOW off.</source>
        <translation>SEGUI disattivato.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="175"/>
        <source>Driving by hand: FOLLOW is off.</source>
        <translation>Guida manuale: SEGUI è disattivato.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="184"/>
        <source>follow: off</source>
        <translation>segui: spento</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="188"/>
        <location filename="../app/main_window.cpp" line="312"/>
        <source>follow: searching</source>
        <translation>segui: in cerca</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="192"/>
        <location filename="../app/main_window.cpp" line="311"/>
        <source>following #%1 · %2 m</source>
        <translation>segue n. %1 · %2 m</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="196"/>
        <location filename="../app/main_window.cpp" line="311"/>
        <source>target #%1 lost · waiting</source>
        <translation>n. %1 perso · in attesa</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="200"/>
        <location filename="../app/main_window.cpp" line="312"/>
        <source>obstacle at %1 m · stopped</source>
        <translation>ostacolo a %1 m · fermo</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="204"/>
        <location filename="../app/main_window.cpp" line="312"/>
        <source>emergency stop</source>
        <translation>arresto di emergenza</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="221"/>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="222"/>
        <source>&amp;Simulator</source>
        <translation>&amp;Simulatore</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="229"/>
        <source>Open &amp;log…</source>
        <translation>Apri &amp;registrazione…</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="231"/>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="233"/>
        <source>&amp;Session</source>
        <translation>&amp;Sessione</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="239"/>
        <source>&amp;View</source>
        <translation>&amp;Vista</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="254"/>
        <source>SLAM map</source>
        <translation>Mappa SLAM</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="255"/>
        <source>Submap outlines</source>
        <translation>Contorni delle sottomappe</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="256"/>
        <source>SLAM trajectory</source>
        <translation>Traiettoria SLAM</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="257"/>
        <source>Loop closures</source>
        <translation>Chiusure di anello</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="258"/>
        <source>Ground truth (simulator)</source>
        <translation>Riferimento reale (simulatore)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="260"/>
        <source>Scan points by odometry</source>
        <translation>Punti delle scansioni da odometria</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="261"/>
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
        <location filename="../app/main_window.cpp" line="264"/>
        <source>&amp;Language</source>
        <translation>&amp;Lingua</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="268"/>
        <source>&amp;Help</source>
        <translation>&amp;Aiuto</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="269"/>
        <source>&amp;About Cicerone</source>
        <translation>&amp;Informazioni su Cicerone</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="270"/>
        <source>About &amp;Qt</source>
        <translation>Informazioni su &amp;Qt</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="274"/>
        <source>Session</source>
        <translation>Sessione</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="278"/>
        <source> Speed </source>
        <translation> Velocità </translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="282"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="284"/>
        <source>Simulation or playback speed relative to real time</source>
        <translation>Velocità della simulazione o della riproduzione rispetto al tempo reale</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="292"/>
        <source>Safety</source>
        <translation>Sicurezza</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="355"/>
        <source>Cannot open the simulator: %1</source>
        <translation>Impossibile aprire il simulatore: %1</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="364"/>
        <source>Cannot open the log: %1</source>
        <translation>Impossibile aprire la registrazione: %1</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="368"/>
        <source>%1 malformed lines skipped (see the log output)</source>
        <translation>%1 righe malformate saltate (vedi i messaggi)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="388"/>
        <source>Open a CARMEN log</source>
        <translation>Apri una registrazione CARMEN</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="388"/>
        <source>CARMEN logs (*.clf *.log *.gz *.bz2);;All files (*)</source>
        <translation>Registrazioni CARMEN (*.clf *.log *.gz *.bz2);;Tutti i file (*)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="419"/>
        <source>laser %1 Hz · odometry %2 Hz · camera %3 Hz</source>
        <translation>laser %1 Hz · odometria %2 Hz · telecamera %3 Hz</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="424"/>
        <source>mapping queue %1/%2, dropped %3</source>
        <translation>coda mappatura %1/%2, scartati %3</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="426"/>
        <source> · SLAM %1 submaps, %2 loop closures, %3 ms/scan</source>
        <translation> · SLAM %1 sottomappe, %2 chiusure di anello, %3 ms/scansione</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="433"/>
        <source>pose %1, %2 m, %3°  ·  cmd %4 m/s %5°/s  ·  t %6 s</source>
        <translation>posa %1, %2 m, %3°  ·  comando %4 m/s %5°/s  ·  t %6 s</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="454"/>
        <source>RELEASE STOP</source>
        <translation>RILASCIA ARRESTO</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="489"/>
        <source>About Cicerone</source>
        <translation>Informazioni su Cicerone</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="490"/>
        <source>&lt;h3&gt;Cicerone %1&lt;/h3&gt;&lt;p&gt;Supervised robot mapping of cultural-heritage sites: the robot follows the curator, maps the site with its laser, and turns the walls into textured 3D models for exhibitions.&lt;/p&gt;&lt;p&gt;Built with Qt %2, VTK, Eigen.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Cicerone %1&lt;/h3&gt;&lt;p&gt;Mappatura robotica supervisionata dei siti del patrimonio culturale: il robot segue la curatrice, mappa il sito con il suo laser e trasforma le pareti in modelli 3D texturizzati per le mostre.&lt;/p&gt;&lt;p&gt;Realizzato con Qt %2, VTK, Eigen.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="498"/>
        <source>Language</source>
        <translation>Lingua</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="499"/>
        <source>The language will change the next time Cicerone starts.</source>
        <translation>La lingua cambierà al prossimo avvio di Cicerone.</translation>
    </message>
</context>
<context>
    <name>cicerone::widgets::CameraView</name>
    <message>
        <location filename="../widgets/camera_view.cpp" line="33"/>
        <source>No camera images</source>
        <translation>Nessuna immagine dalla telecamera</translation>
    </message>
    <message>
        <location filename="../widgets/camera_view.cpp" line="42"/>
        <source>%1 × %2  |  %3 Hz  |  t = %4 s</source>
        <translation>%1 × %2  |  %3 Hz  |  t = %4 s</translation>
    </message>
</context>
<context>
    <name>cicerone::widgets::LidarView</name>
    <message>
        <source>Laser scan in the robot frame. Wheel: zoom, drag: pan, double-click: reset.</source>
        <translation type="vanished">Scansione laser nel sistema del robot. Rotella: zoom, trascina: sposta, doppio clic: ripristina.</translation>
    </message>
    <message>
        <location filename="../widgets/lidar_view.cpp" line="15"/>
        <source>Laser scan in the robot frame. Wheel: zoom, drag: pan, double-click: reset, click a person: follow her.</source>
        <translation>Scansione laser nel riferimento del robot. Rotella: zoom, trascinamento: sposta, doppio clic: ripristina, clic su una persona: seguirla.</translation>
    </message>
    <message>
        <location filename="../widgets/lidar_view.cpp" line="133"/>
        <source>%1 beams  |  scan %2 Hz  |  view %3 fps  |  t = %4 s</source>
        <translation>%1 raggi  |  scansioni %2 Hz  |  vista %3 fps  |  t = %4 s</translation>
    </message>
    <message>
        <location filename="../widgets/lidar_view.cpp" line="138"/>
        <source>waiting for laser scans</source>
        <translation>in attesa di scansioni laser</translation>
    </message>
    <message>
        <location filename="../widgets/lidar_view.cpp" line="161"/>
        <source>FOLLOW: searching (nearest moving person within 1 m in front, or click one)</source>
        <translation>SEGUI: in cerca (la persona in movimento più vicina entro 1 m davanti, o fate clic su una)</translation>
    </message>
    <message>
        <location filename="../widgets/lidar_view.cpp" line="164"/>
        <source>FOLLOW: following #%1 at %2 m</source>
        <translation>SEGUI: segue n. %1 a %2 m</translation>
    </message>
    <message>
        <location filename="../widgets/lidar_view.cpp" line="167"/>
        <source>FOLLOW: #%1 lost, stopped and waiting for her</source>
        <translation>SEGUI: n. %1 perso, fermo in attesa</translation>
    </message>
    <message>
        <location filename="../widgets/lidar_view.cpp" line="170"/>
        <source>FOLLOW: stopped, obstacle at %1 m</source>
        <translation>SEGUI: fermo, ostacolo a %1 m</translation>
    </message>
    <message>
        <location filename="../widgets/lidar_view.cpp" line="173"/>
        <source>FOLLOW: emergency stop engaged</source>
        <translation>SEGUI: arresto di emergenza inserito</translation>
    </message>
</context>
<context>
    <name>cicerone::widgets::MapCanvas</name>
    <message>
        <location filename="../widgets/map_canvas.cpp" line="39"/>
        <source>Wheel: zoom about the cursor, drag: pan</source>
        <translation>Rotella: zoom attorno al cursore, trascina: sposta</translation>
    </message>
</context>
<context>
    <name>cicerone::widgets::TeleopPad</name>
    <message>
        <location filename="../widgets/teleop_pad.cpp" line="12"/>
        <source>Forward (W or ↑)</source>
        <translation>Avanti (W o ↑)</translation>
    </message>
    <message>
        <location filename="../widgets/teleop_pad.cpp" line="13"/>
        <source>Turn left (A or ←)</source>
        <translation>Gira a sinistra (A o ←)</translation>
    </message>
    <message>
        <location filename="../widgets/teleop_pad.cpp" line="14"/>
        <source>Turn right (D or →)</source>
        <translation>Gira a destra (D o →)</translation>
    </message>
    <message>
        <location filename="../widgets/teleop_pad.cpp" line="15"/>
        <source>Slow back (S or ↓)</source>
        <translation>Indietro piano (S o ↓)</translation>
    </message>
    <message>
        <location filename="../widgets/teleop_pad.cpp" line="16"/>
        <source>Hold to drive</source>
        <translation>Tieni premuto per guidare</translation>
    </message>
</context>
</TS>
