<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it_IT" sourcelanguage="en">
<context>
    <name>cicerone::app::FloorPlanController</name>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="28"/>
        <source>E&amp;xtract floor plan</source>
        <translation>E&amp;strai la pianta</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="32"/>
        <source>Walls, corners and doors from the SLAM map, in the background; your corrections are kept</source>
        <translation>Muri, angoli e porte dalla mappa SLAM, in background; le tue correzioni restano</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="35"/>
        <source>&amp;Cancel extraction</source>
        <translation>&amp;Annulla l&apos;estrazione</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="38"/>
        <source>&amp;Draw wall</source>
        <translation>&amp;Disegna un muro</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="41"/>
        <source>Press, drag and release on the map to draw a missing wall</source>
        <translation>Premi, trascina e rilascia sulla mappa per disegnare un muro mancante</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="46"/>
        <source>D&amp;elete selected wall</source>
        <translation>E&amp;limina il muro selezionato</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="51"/>
        <source>Show floor &amp;plan</source>
        <translation>Mostra la &amp;pianta</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="64"/>
        <source>Cancel</source>
        <translation>Annulla</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="74"/>
        <source>Floor plan extraction cancelled.</source>
        <translation>Estrazione della pianta annullata.</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="127"/>
        <source>No SLAM map yet: start a session and let the robot map first.</source>
        <translation>Ancora nessuna mappa SLAM: avvia una sessione e lascia prima mappare il robot.</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="134"/>
        <source>Extracting the floor plan</source>
        <translation>Estrazione della pianta</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="157"/>
        <source>Floor plan: %1 walls, %2 corners, %3 openings in %4 s.</source>
        <translation>Pianta: %1 muri, %2 angoli, %3 aperture in %4 s.</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="163"/>
        <source>%1 walls kept their ids; %2 of your %3 corrections apply.</source>
        <translation>%1 muri hanno mantenuto il loro id; %2 delle tue %3 correzioni si applicano.</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="170"/>
        <source>From the live map: %1.</source>
        <translation>Dalla mappa in tempo reale: %1.</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="232"/>
        <source>Move a corner of wall %1</source>
        <translation>Sposta un angolo del muro %1</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="233"/>
        <source>Move an end of wall %1</source>
        <translation>Sposta un&apos;estremità del muro %1</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="235"/>
        <source>Split wall %1</source>
        <translation>Dividi il muro %1</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="237"/>
        <source>Merge walls %1 and %2</source>
        <translation>Unisci i muri %1 e %2</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="239"/>
        <source>Delete wall %1</source>
        <translation>Elimina il muro %1</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="241"/>
        <source>Draw wall %1</source>
        <translation>Disegna il muro %1</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_controller.cpp" line="243"/>
        <source>Set the height of wall %1 to %2 m</source>
        <translation>Imposta l&apos;altezza del muro %1 a %2 m</translation>
    </message>
</context>
<context>
    <name>cicerone::app::FloorPlanJob</name>
    <message>
        <location filename="../app/floor_plan_job.cpp" line="47"/>
        <source>Reading the SLAM map</source>
        <translation>Lettura della mappa SLAM</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_job.cpp" line="50"/>
        <location filename="../app/floor_plan_job.cpp" line="56"/>
        <source>Scanning the map from the trajectory</source>
        <translation>Scansione della mappa dalla traiettoria</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_job.cpp" line="60"/>
        <source>Fitting walls</source>
        <translation>Ricerca dei muri</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_job.cpp" line="66"/>
        <source>Done</source>
        <translation>Fatto</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_job.cpp" line="71"/>
        <source>Reading the journal</source>
        <translation>Lettura del giornale di sessione</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_job.cpp" line="77"/>
        <source>the journal is unreadable (%1)</source>
        <translation>il giornale di sessione è illeggibile (%1)</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_job.cpp" line="78"/>
        <location filename="../app/floor_plan_job.cpp" line="92"/>
        <source>Extracting from the live map: %1</source>
        <translation>Estrazione dalla mappa in tempo reale: %1</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_job.cpp" line="81"/>
        <location filename="../app/floor_plan_job.cpp" line="84"/>
        <source>Re-optimising the map</source>
        <translation>Ri-ottimizzazione della mappa</translation>
    </message>
    <message>
        <location filename="../app/floor_plan_job.cpp" line="91"/>
        <source>the live map has no trajectory to fit the re-optimised one to</source>
        <translation>la mappa in tempo reale non ha una traiettoria a cui allineare quella ri-ottimizzata</translation>
    </message>
</context>
<context>
    <name>cicerone::app::MainWindow</name>
    <message>
        <location filename="../app/main_window.cpp" line="49"/>
        <source>Cicerone</source>
        <translation>Cicerone</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="66"/>
        <source>Following person #%1.</source>
        <translation>Segue la persona n. %1.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="97"/>
        <source>cursor %1, %2 m</source>
        <translation>cursore %1, %2 m</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="122"/>
        <source>Lidar</source>
        <translation>Lidar</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="123"/>
        <source>Camera</source>
        <translation>Telecamera</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="124"/>
        <source>3D model</source>
        <translation>Modello 3D</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="125"/>
        <source>Drive</source>
        <translation>Guida</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="126"/>
        <source>Node</source>
        <translation>Nodo</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="128"/>
        <source>Wall</source>
        <translation>Muro</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="142"/>
        <source>&amp;Start</source>
        <translation>&amp;Avvia</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="144"/>
        <source>Start or resume the session (Ctrl+R)</source>
        <translation>Avvia o riprendi la sessione (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="147"/>
        <source>&amp;Pause</source>
        <translation>&amp;Pausa</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="154"/>
        <source>S&amp;tep</source>
        <translation>&amp;Passo</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="156"/>
        <source>Paused: advance to the next laser scan (Ctrl+T)</source>
        <translation>In pausa: avanza alla prossima scansione laser (Ctrl+T)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="159"/>
        <source>St&amp;op</source>
        <translation>&amp;Ferma</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="160"/>
        <source>End the session and close the source</source>
        <translation>Termina la sessione e chiudi la sorgente</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="166"/>
        <location filename="../app/main_window.cpp" line="701"/>
        <source>EMERGENCY STOP</source>
        <translation>ARRESTO DI EMERGENZA</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="170"/>
        <source>Stops the robot at once and keeps it stopped until released (Space or Esc engages; click to release)</source>
        <translation>Ferma subito il robot e lo tiene fermo finché non viene rilasciato (Spazio o Esc lo attivano; clic per rilasciare)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="174"/>
        <source>FOLLOW</source>
        <translation>SEGUI</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="177"/>
        <source>Follow the curator: the nearest moving person within 1 m in front of the robot, or the person you click in the lidar view (F). Driving by hand ends it.</source>
        <translation>Segue la curatrice: la persona in movimento più vicina entro 1 m davanti al robot, oppure la persona su cui si fa clic nella vista lidar (F). La guida manuale lo interrompe.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="182"/>
        <source>Node HERE</source>
        <translation>Nodo QUI</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="184"/>
        <source>CREATE-A-NODE-HERE: register a place where the curator stands (needs FOLLOW) (N)</source>
        <translation>CREA-UN-NODO-QUI: registra un luogo dove si trova la curatrice (serve SEGUI) (N)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="188"/>
        <source>Node THERE</source>
        <translation>Nodo LÌ</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="190"/>
        <source>CREATE-A-NODE-THERE: register a place where the robot is (Shift+N). Shift+click on the map: a node there.</source>
        <translation>CREA-UN-NODO-LÌ: registra un luogo dove si trova il robot (Maiusc+N). Maiusc+clic sulla mappa: un nodo lì.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="194"/>
        <source>QUIT guidance</source>
        <translation>FINE guida</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="195"/>
        <source>End the guidance: no more nodes; the map stays for review</source>
        <translation>Termina la guida: niente più nodi; la mappa resta per la revisione</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="199"/>
        <source>Guidance ended. The map and its nodes stay for review.</source>
        <translation>Guida terminata. La mappa e i suoi nodi restano per la revisione.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="202"/>
        <source>&amp;Fit map</source>
        <translation>&amp;Adatta mappa</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="221"/>
        <source>&amp;Optimise map now</source>
        <translation>&amp;Ottimizza la mappa ora</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="221"/>
        <source>Close every loop found so far and settle the map on its first scan, as at QUIT: for a replay that has ended, or before reviewing (Ctrl+Shift+O)</source>
        <translation>Chiude ogni anello trovato finora e assesta la mappa sulla sua prima scansione, come a FINE guida: per una riproduzione terminata, o prima della revisione (Ctrl+Maiusc+O)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="221"/>
        <source>Optimising the map: it settles in a moment.</source>
        <translation>Ottimizzazione della mappa: si assesta tra un momento.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="221"/>
        <source>No session: nothing to optimise.</source>
        <translation>Nessuna sessione: niente da ottimizzare.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="215"/>
        <source>Emergency stop engaged: the robot will not move until you release it.</source>
        <translation>Arresto di emergenza attivo: il robot non si muoverà finché non lo rilasci.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="217"/>
        <source>Emergency stop released.</source>
        <translation>Arresto di emergenza rilasciato.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="225"/>
        <source>FOLLOW on: walk in front of the robot, within 1 m.</source>
        <translation>SEGUI attivo: camminate davanti al robot, entro 1 m.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="226"/>
        <source>FOLLOW off.</source>
        <translation>SEGUI disattivato.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="246"/>
        <source>Node where the curator is</source>
        <translation>Nodo dove si trova la curatrice</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="247"/>
        <source>Node where the robot is</source>
        <translation>Nodo dove si trova il robot</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="248"/>
        <source>Node on the map</source>
        <translation>Nodo sulla mappa</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="249"/>
        <source>Place %1</source>
        <translation>Luogo %1</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="291"/>
        <source>Driving by hand: FOLLOW is off.</source>
        <translation>Guida manuale: SEGUI è disattivato.</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="300"/>
        <source>follow: off</source>
        <translation>segui: spento</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="304"/>
        <location filename="../app/main_window.cpp" line="497"/>
        <source>follow: searching</source>
        <translation>segui: in cerca</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="308"/>
        <location filename="../app/main_window.cpp" line="496"/>
        <source>following #%1 · %2 m</source>
        <translation>segue n. %1 · %2 m</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="349"/>
        <source> · backing off</source>
        <translation> · arretra</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="312"/>
        <location filename="../app/main_window.cpp" line="496"/>
        <source>target #%1 lost · waiting</source>
        <translation>n. %1 perso · in attesa</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="316"/>
        <location filename="../app/main_window.cpp" line="497"/>
        <source>obstacle at %1 m · stopped</source>
        <translation>ostacolo a %1 m · fermo</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="320"/>
        <location filename="../app/main_window.cpp" line="497"/>
        <source>emergency stop</source>
        <translation>arresto di emergenza</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="360"/>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="361"/>
        <source>&amp;Simulator</source>
        <translation>&amp;Simulatore</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="368"/>
        <source>Open &amp;log…</source>
        <translation>Apri &amp;registrazione…</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="372"/>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="374"/>
        <source>&amp;Edit</source>
        <translation>&amp;Modifica</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="375"/>
        <source>&amp;Undo</source>
        <translation>&amp;Annulla</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="378"/>
        <source>&amp;Redo</source>
        <translation>&amp;Ripeti</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="391"/>
        <source>&amp;Session</source>
        <translation>&amp;Sessione</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="398"/>
        <source>&amp;Map</source>
        <translation>M&amp;appa</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="419"/>
        <source>&amp;View</source>
        <translation>&amp;Vista</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="434"/>
        <source>SLAM map</source>
        <translation>Mappa SLAM</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="435"/>
        <source>Submap outlines</source>
        <translation>Contorni delle sottomappe</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="436"/>
        <source>SLAM trajectory</source>
        <translation>Traiettoria SLAM</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="437"/>
        <source>Loop closures</source>
        <translation>Chiusure di anello</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="438"/>
        <source>Nodes</source>
        <translation>Nodi</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="439"/>
        <source>Robot&apos;s nodes (R-nodes)</source>
        <translation>Nodi del robot (nodi R)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="442"/>
        <source>Ground truth (simulator)</source>
        <translation>Riferimento reale (simulatore)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="443"/>
        <source>Missing wall texture</source>
        <translation>Texture mancanti sulle pareti</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="445"/>
        <source>Scan points by odometry</source>
        <translation>Punti delle scansioni da odometria</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="446"/>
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
        <location filename="../app/main_window.cpp" line="449"/>
        <source>&amp;Language</source>
        <translation>&amp;Lingua</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="453"/>
        <source>&amp;Help</source>
        <translation>&amp;Aiuto</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="454"/>
        <source>&amp;About Cicerone</source>
        <translation>&amp;Informazioni su Cicerone</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="455"/>
        <source>About &amp;Qt</source>
        <translation>Informazioni su &amp;Qt</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="459"/>
        <source>Session</source>
        <translation>Sessione</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="463"/>
        <source> Speed </source>
        <translation> Velocità </translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="467"/>
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="469"/>
        <source>Simulation or playback speed relative to real time</source>
        <translation>Velocità della simulazione o della riproduzione rispetto al tempo reale</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="477"/>
        <source>Safety</source>
        <translation>Sicurezza</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="547"/>
        <source>Cannot open the simulator: %1</source>
        <translation>Impossibile aprire il simulatore: %1</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="556"/>
        <source>Cannot open the log: %1</source>
        <translation>Impossibile aprire la registrazione: %1</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="560"/>
        <source>%1 malformed lines skipped (see the log output)</source>
        <translation>%1 righe malformate saltate (vedi i messaggi)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="580"/>
        <source>Open a CARMEN log</source>
        <translation>Apri una registrazione CARMEN</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="580"/>
        <source>CARMEN logs (*.clf *.log *.gz *.bz2);;All files (*)</source>
        <translation>Registrazioni CARMEN (*.clf *.log *.gz *.bz2);;Tutti i file (*)</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="619"/>
        <source>laser %1 Hz · odometry %2 Hz · camera %3 Hz</source>
        <translation>laser %1 Hz · odometria %2 Hz · telecamera %3 Hz</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="624"/>
        <source>mapping queue %1/%2, dropped %3</source>
        <translation>coda mappatura %1/%2, scartati %3</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="626"/>
        <source> · SLAM %1 submaps, %2 loop closures, %3 ms/scan</source>
        <translation> · SLAM %1 sottomappe, %2 chiusure di anello, %3 ms/scansione</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="633"/>
        <source>pose %1, %2 m, %3°  ·  cmd %4 m/s %5°/s  ·  t %6 s</source>
        <translation>posa %1, %2 m, %3°  ·  comando %4 m/s %5°/s  ·  t %6 s</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="662"/>
        <source>Cicerone — %1</source>
        <translation>Cicerone — %1</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="701"/>
        <source>RELEASE STOP</source>
        <translation>RILASCIA ARRESTO</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="736"/>
        <source>About Cicerone</source>
        <translation>Informazioni su Cicerone</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="737"/>
        <source>&lt;h3&gt;Cicerone %1&lt;/h3&gt;&lt;p&gt;Supervised robot mapping of cultural-heritage sites: the robot follows the curator, maps the site with its laser, and turns the walls into textured 3D models for exhibitions.&lt;/p&gt;&lt;p&gt;Built with Qt %2, VTK, Eigen.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Cicerone %1&lt;/h3&gt;&lt;p&gt;Mappatura robotica supervisionata dei siti del patrimonio culturale: il robot segue la curatrice, mappa il sito con il suo laser e trasforma le pareti in modelli 3D texturizzati per le mostre.&lt;/p&gt;&lt;p&gt;Realizzato con Qt %2, VTK, Eigen.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="745"/>
        <source>Language</source>
        <translation>Lingua</translation>
    </message>
    <message>
        <location filename="../app/main_window.cpp" line="746"/>
        <source>The language will change the next time Cicerone starts.</source>
        <translation>La lingua cambierà al prossimo avvio di Cicerone.</translation>
    </message>
</context>
<context>
    <name>cicerone::app::NodeDialog</name>
    <message>
        <source>exhibit</source>
        <translation type="vanished">opera</translation>
    </message>
    <message>
        <source>room</source>
        <translation type="vanished">sala</translation>
    </message>
    <message>
        <source>door</source>
        <translation type="vanished">porta</translation>
    </message>
    <message>
        <source>corner</source>
        <translation type="vanished">angolo</translation>
    </message>
    <message>
        <source>exit</source>
        <translation type="vanished">uscita</translation>
    </message>
    <message>
        <source>other</source>
        <translation type="vanished">altro</translation>
    </message>
    <message>
        <location filename="../app/node_dialog.cpp" line="21"/>
        <source>What is here, for the exhibition</source>
        <translation>Che cosa c&apos;è qui, per la mostra</translation>
    </message>
    <message>
        <location filename="../app/node_dialog.cpp" line="23"/>
        <source>&amp;Label</source>
        <translation>&amp;Etichetta</translation>
    </message>
    <message>
        <location filename="../app/node_dialog.cpp" line="24"/>
        <source>&amp;Category</source>
        <translation>&amp;Categoria</translation>
    </message>
    <message>
        <location filename="../app/node_dialog.cpp" line="25"/>
        <source>&amp;Notes</source>
        <translation>&amp;Note</translation>
    </message>
</context>
<context>
    <name>cicerone::app::SessionFiles</name>
    <message>
        <location filename="../app/session_files.cpp" line="47"/>
        <source>Rebuilding the map %p%</source>
        <translation>Ricostruzione della mappa %p%</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="49"/>
        <source>Cancel</source>
        <translation>Annulla</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="69"/>
        <source>Cannot rebuild the map: %1</source>
        <translation>Impossibile ricostruire la mappa: %1</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="73"/>
        <source>Rebuilding cancelled: the cached map is shown.</source>
        <translation>Ricostruzione annullata: si vede la mappa salvata.</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="98"/>
        <source>Cicerone sessions (*.cicerone)</source>
        <translation>Sessioni di Cicerone (*.cicerone)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="99"/>
        <source>&amp;New session…</source>
        <translation>&amp;Nuova sessione…</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="100"/>
        <source>Record a new session</source>
        <translation>Registra una nuova sessione</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="107"/>
        <source>Open &amp;session…</source>
        <translation>Apri &amp;sessione…</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="107"/>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="108"/>
        <source>Open a session</source>
        <translation>Apri una sessione</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="112"/>
        <source>Recent sessions</source>
        <translation>Sessioni recenti</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="114"/>
        <source>Save session &amp;as…</source>
        <translation>Salva sessione &amp;come…</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="115"/>
        <source>Save the session as</source>
        <translation>Salva la sessione come</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="120"/>
        <source>Cannot save the session: %1</source>
        <translation>Impossibile salvare la sessione: %1</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="122"/>
        <source>Recording into %1</source>
        <translation>Registrazione in %1</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="125"/>
        <source>&amp;Replay a session…</source>
        <translation>&amp;Riproduci una sessione…</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="126"/>
        <source>Replay a session</source>
        <translation>Riproduci una sessione</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="129"/>
        <source>Cannot replay the session: %1</source>
        <translation>Impossibile riprodurre la sessione: %1</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="132"/>
        <source>&amp;Export</source>
        <translation>&amp;Esporta</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="134"/>
        <source>glTF binary (*.glb)</source>
        <translation>glTF binario (*.glb)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="134"/>
        <source>OBJ with materials (*.obj)</source>
        <translation>OBJ con materiali (*.obj)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="135"/>
        <source>PLY mesh (*.ply)</source>
        <translation>Mesh PLY (*.ply)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="135"/>
        <source>PLY point cloud (*.ply)</source>
        <translation>Nuvola di punti PLY (*.ply)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="136"/>
        <source>X3D (*.x3d)</source>
        <translation>X3D (*.x3d)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="136"/>
        <source>VRML 97 (*.wrl)</source>
        <translation>VRML 97 (*.wrl)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="137"/>
        <source>Floor plan, SVG (*.svg)</source>
        <translation>Pianta, SVG (*.svg)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="137"/>
        <source>Occupancy map, PNG (*.png)</source>
        <translation>Mappa di occupazione, PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="138"/>
        <source>Occupancy map for ROS, PGM + YAML (*.pgm)</source>
        <translation>Mappa di occupazione per ROS, PGM + YAML (*.pgm)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="139"/>
        <source>Topological map, JSON (*.json)</source>
        <translation>Mappa topologica, JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="140"/>
        <source>Topological map, GraphML (*.graphml)</source>
        <translation>Mappa topologica, GraphML (*.graphml)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="141"/>
        <source>Trajectory, CSV (*.csv)</source>
        <translation>Traiettoria, CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="145"/>
        <source>Export</source>
        <translation>Esporta</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="148"/>
        <source>Exported %1</source>
        <translation>Esportato %1</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="151"/>
        <source>E&amp;xhibition package…</source>
        <translation>Pacchetto per la mo&amp;stra…</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="152"/>
        <source>Folder for the exhibition package</source>
        <translation>Cartella per il pacchetto della mostra</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="155"/>
        <source>Exhibition package written to %1 (open index.html)</source>
        <translation>Pacchetto della mostra scritto in %1 (aprire index.html)</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="171"/>
        <source>Cannot open the session: %1</source>
        <translation>Impossibile aprire la sessione: %1</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="191"/>
        <source>The undo history is unreadable and was left out: %1</source>
        <translation>La cronologia delle modifiche è illeggibile ed è stata tralasciata: %1</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="201"/>
        <source>The cached map is unreadable; rebuilding it from the journal.</source>
        <translation>La mappa salvata è illeggibile; la si ricostruisce dal giornale.</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="202"/>
        <source>The cached map is older than the journal (%1 of %2 records); rebuilding.</source>
        <translation>La mappa salvata è più vecchia del giornale (%1 di %2 registrazioni); ricostruzione in corso.</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="205"/>
        <source>Opened %1</source>
        <translation>Aperto %1</translation>
    </message>
    <message>
        <location filename="../app/session_files.cpp" line="223"/>
        <source>Map rebuilt from the journal: %1 records, %2 skipped</source>
        <translation>Mappa ricostruita dal giornale: %1 registrazioni, %2 saltate</translation>
    </message>
</context>
<context>
    <name>cicerone::app::WallTextureController</name>
    <message>
        <location filename="../app/wall_texture_controller.cpp" line="19"/>
        <source>&amp;Texture the walls</source>
        <translation>&amp;Applica le texture alle pareti</translation>
    </message>
    <message>
        <location filename="../app/wall_texture_controller.cpp" line="20"/>
        <source>Lay the camera&apos;s images on the floor plan&apos;s walls (3D view), and mark on the map where a wall has no texture yet</source>
        <translation>Stende le immagini della telecamera sulle pareti della pianta (vista 3D) e segna sulla mappa dove una parete non ha ancora texture</translation>
    </message>
    <message>
        <location filename="../app/wall_texture_controller.cpp" line="23"/>
        <source>Cancel texturing</source>
        <translation>Annulla le texture</translation>
    </message>
    <message>
        <location filename="../app/wall_texture_controller.cpp" line="26"/>
        <source>Show wall textures</source>
        <translation>Mostra le texture delle pareti</translation>
    </message>
    <message>
        <location filename="../app/wall_texture_controller.cpp" line="38"/>
        <source>Texturing the walls %p%</source>
        <translation>Texture delle pareti %p%</translation>
    </message>
    <message>
        <location filename="../app/wall_texture_controller.cpp" line="41"/>
        <source>Cancel</source>
        <translation>Annulla</translation>
    </message>
    <message>
        <location filename="../app/wall_texture_controller.cpp" line="51"/>
        <source>Wall texturing cancelled.</source>
        <translation>Texture delle pareti annullate.</translation>
    </message>
    <message>
        <location filename="../app/wall_texture_controller.cpp" line="55"/>
        <source>Wall texturing failed: %1</source>
        <translation>Texture delle pareti non riuscite: %1</translation>
    </message>
    <message>
        <location filename="../app/wall_texture_controller.cpp" line="82"/>
        <source>The walls are textured from a recorded session&apos;s images: record or open a session first.</source>
        <translation>Le texture delle pareti vengono dalle immagini di una sessione registrata: prima registra o apri una sessione.</translation>
    </message>
    <message>
        <location filename="../app/wall_texture_controller.cpp" line="88"/>
        <source>Extract the floor plan first: its walls are what is textured.</source>
        <translation>Prima estrai la pianta: le texture vanno sulle sue pareti.</translation>
    </message>
    <message>
        <location filename="../app/wall_texture_controller.cpp" line="121"/>
        <source>Walls textured: %1 faces from %2 images, %3 % of what the camera saw; %4 stretches (orange on the map) still need the camera. %5 s.</source>
        <translation>Pareti con texture: %1 facce da %2 immagini, %3 % di ciò che la telecamera ha visto; %4 tratti (in arancione sulla mappa) aspettano ancora la telecamera. %5 s.</translation>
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
    <name>cicerone::widgets::FloorPlanItem</name>
    <message>
        <location filename="../widgets/floor_plan_item.cpp" line="229"/>
        <source>Split wall %1 here</source>
        <translation>Dividi qui il muro %1</translation>
    </message>
    <message>
        <location filename="../widgets/floor_plan_item.cpp" line="232"/>
        <source>Merge with the selected wall %1</source>
        <translation>Unisci al muro selezionato %1</translation>
    </message>
    <message>
        <location filename="../widgets/floor_plan_item.cpp" line="233"/>
        <source>Delete wall %1</source>
        <translation>Elimina il muro %1</translation>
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
        <location filename="../widgets/lidar_view.cpp" line="164"/>
        <source>, backing away (rear sonars clear)</source>
        <translation>, arretra (sonar posteriori liberi)</translation>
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
        <location filename="../widgets/map_canvas.cpp" line="44"/>
        <source>Wheel: zoom about the cursor, drag: pan</source>
        <translation>Rotella: zoom attorno al cursore, trascina: sposta</translation>
    </message>
    <message>
        <location filename="../widgets/map_canvas.cpp" line="72"/>
        <source>No camera texture here yet: drive along this wall again</source>
        <translation>Qui non c&apos;è ancora texture: ripassa lungo questa parete</translation>
    </message>
</context>
<context>
    <name>cicerone::widgets::ModelView</name>
    <message>
        <location filename="../widgets/model_view.cpp" line="256"/>
        <source>Wireframe</source>
        <translation>Fil di ferro</translation>
    </message>
    <message>
        <location filename="../widgets/model_view.cpp" line="260"/>
        <source>The floor plan&apos;s walls as outlines (off: solid)</source>
        <translation>I muri della pianta come contorni (disattivato: pieni)</translation>
    </message>
    <message>
        <location filename="../widgets/model_view.cpp" line="262"/>
        <source>Floor and ceiling</source>
        <translation>Pavimento e soffitto</translation>
    </message>
    <message>
        <location filename="../widgets/model_view.cpp" line="266"/>
        <source>Ground truth</source>
        <translation>Riferimento reale</translation>
    </message>
    <message>
        <location filename="../widgets/model_view.cpp" line="271"/>
        <source>The simulator&apos;s true walls, to compare the floor plan with (simulator only)</source>
        <translation>I muri veri del simulatore, per confrontarli con la pianta (solo simulatore)</translation>
    </message>
    <message>
        <location filename="../widgets/model_view.cpp" line="274"/>
        <source>Top</source>
        <translation>Dall&apos;alto</translation>
    </message>
    <message>
        <location filename="../widgets/model_view.cpp" line="275"/>
        <source>Perspective</source>
        <translation>Prospettiva</translation>
    </message>
</context>
<context>
    <name>cicerone::widgets::NodeCategoryBox</name>
    <message>
        <location filename="../widgets/node_category_box.cpp" line="7"/>
        <source>exhibit</source>
        <translation>opera</translation>
    </message>
    <message>
        <location filename="../widgets/node_category_box.cpp" line="7"/>
        <source>room</source>
        <translation>sala</translation>
    </message>
    <message>
        <location filename="../widgets/node_category_box.cpp" line="8"/>
        <source>door</source>
        <translation>porta</translation>
    </message>
    <message>
        <location filename="../widgets/node_category_box.cpp" line="8"/>
        <source>corner</source>
        <translation>angolo</translation>
    </message>
    <message>
        <location filename="../widgets/node_category_box.cpp" line="9"/>
        <source>exit</source>
        <translation>uscita</translation>
    </message>
    <message>
        <location filename="../widgets/node_category_box.cpp" line="9"/>
        <source>other</source>
        <translation>altro</translation>
    </message>
</context>
<context>
    <name>cicerone::widgets::NodeInspector</name>
    <message>
        <source>exhibit</source>
        <translation type="vanished">opera</translation>
    </message>
    <message>
        <source>room</source>
        <translation type="vanished">sala</translation>
    </message>
    <message>
        <source>door</source>
        <translation type="vanished">porta</translation>
    </message>
    <message>
        <source>corner</source>
        <translation type="vanished">angolo</translation>
    </message>
    <message>
        <source>exit</source>
        <translation type="vanished">uscita</translation>
    </message>
    <message>
        <source>other</source>
        <translation type="vanished">altro</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="51"/>
        <source>&amp;Label</source>
        <translation>&amp;Etichetta</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="52"/>
        <source>&amp;Category</source>
        <translation>&amp;Categoria</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="53"/>
        <source>&amp;Notes</source>
        <translation>&amp;Note</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="55"/>
        <source>&amp;Apply label</source>
        <translation>&amp;Applica etichetta</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="57"/>
        <source>&amp;Delete node</source>
        <translation>&amp;Elimina nodo</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="67"/>
        <source>Another node, to merge into this one or to connect with it</source>
        <translation>Un altro nodo, da unire a questo o da collegare a esso</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="68"/>
        <source>&amp;Merge into this</source>
        <translation>&amp;Unisci a questo</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="70"/>
        <source>The other node is the same place: it disappears and this node takes its edges</source>
        <translation>L&apos;altro nodo è lo stesso luogo: scompare e questo nodo ne prende i collegamenti</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="71"/>
        <source>C&amp;onnect</source>
        <translation>C&amp;ollega</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="143"/>
        <source>No node selected</source>
        <translation>Nessun nodo selezionato</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="144"/>
        <source>Click a node on the map to see it here; drag it to move it.</source>
        <translation>Fai clic su un nodo della mappa per vederlo qui; trascinalo per spostarlo.</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="149"/>
        <source>U-node %1: %2</source>
        <translation>Nodo U %1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="150"/>
        <source>R-node %1: %2</source>
        <translation>Nodo R %1: %2</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="151"/>
        <source>x %1 m, y %2 m, heading %3°; made at %4 s%5</source>
        <translation>x %1 m, y %2 m, direzione %3°; creato a %4 s%5</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="156"/>
        <source>; placed by you</source>
        <translation>; posizionato da te</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="174"/>
        <source>The robot looks around here: 8 views, every 45°.</source>
        <translation>Qui il robot si guarda intorno: 8 viste, ogni 45°.</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="175"/>
        <source>An R-node has only the robot&apos;s front view.</source>
        <translation>Un nodo R ha solo la vista frontale del robot.</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="177"/>
        <source>Look-around: %1 of 8 views, %2 with an image%3</source>
        <translation>Giro di osservazione: %1 di 8 viste, %2 con immagine%3</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="180"/>
        <source> (cut short)</source>
        <translation> (interrotto)</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="189"/>
        <source>%1° from where the robot stood</source>
        <translation>%1° da dove si trovava il robot</translation>
    </message>
    <message>
        <location filename="../widgets/node_inspector.cpp" line="192"/>
        <source>%1°: no image</source>
        <translation>%1°: nessuna immagine</translation>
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
<context>
    <name>cicerone::widgets::WallInspector</name>
    <message>
        <location filename="../widgets/wall_inspector.cpp" line="22"/>
        <source>Delete wall</source>
        <translation>Elimina il muro</translation>
    </message>
    <message>
        <location filename="../widgets/wall_inspector.cpp" line="30"/>
        <source>Length</source>
        <translation>Lunghezza</translation>
    </message>
    <message>
        <location filename="../widgets/wall_inspector.cpp" line="35"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location filename="../widgets/wall_inspector.cpp" line="37"/>
        <source>Height</source>
        <translation>Altezza</translation>
    </message>
    <message>
        <location filename="../widgets/wall_inspector.cpp" line="38"/>
        <source>Support</source>
        <translation>Supporto</translation>
    </message>
    <message>
        <location filename="../widgets/wall_inspector.cpp" line="39"/>
        <source>Confidence</source>
        <translation>Affidabilità</translation>
    </message>
    <message>
        <location filename="../widgets/wall_inspector.cpp" line="58"/>
        <source>No wall selected. Click a wall on the map or in the 3D view.</source>
        <translation>Nessun muro selezionato. Fai clic su un muro nella mappa o nella vista 3D.</translation>
    </message>
    <message>
        <location filename="../widgets/wall_inspector.cpp" line="65"/>
        <source>Wall %1</source>
        <translation>Muro %1</translation>
    </message>
    <message>
        <location filename="../widgets/wall_inspector.cpp" line="66"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/wall_inspector.cpp" line="71"/>
        <source>%n scan point(s)</source>
        <translation>
            <numerusform>%n punto di scansione</numerusform>
            <numerusform>%n punti di scansione</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../widgets/wall_inspector.cpp" line="72"/>
        <source>drawn by hand</source>
        <translation>disegnato a mano</translation>
    </message>
    <message>
        <location filename="../widgets/wall_inspector.cpp" line="73"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../widgets/wall_inspector.cpp" line="74"/>
        <source>–</source>
        <translation>–</translation>
    </message>
</context>
</TS>
