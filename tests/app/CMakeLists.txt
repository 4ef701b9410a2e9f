# GUI tests of the whole window. OpenGL widgets need a real X server: run under Xvfb (xcb).
find_package(Qt6 REQUIRED COMPONENTS Test)
set(CMAKE_AUTOMOC ON)
add_executable(cicerone_app_tests main_window_test.cpp)
target_link_libraries(cicerone_app_tests PRIVATE cicerone_app Qt6::Test cicerone_warnings)
target_compile_definitions(cicerone_app_tests PRIVATE
  CICERONE_ARTIFACTS_DIR="${CICERONE_ARTIFACTS_DIR}" CICERONE_DATASETS_DIR="${CICERONE_DATASETS_DIR}"
  CICERONE_QM_DIR="${PROJECT_BINARY_DIR}/app")
add_dependencies(cicerone_app_tests release_translations)
add_test(NAME app.main_window
  COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:cicerone_app_tests>)
# About 190 s on the 2-core machine since each wall face is textured every way (session 14).
set_tests_properties(app.main_window PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config"
  TIMEOUT 500)

# The window's chrome: the emergency stop in sight at any width and after any saved layout,
# and the Italian interface.
add_executable(cicerone_window_chrome_tests window_chrome_test.cpp)
target_link_libraries(cicerone_window_chrome_tests PRIVATE cicerone_app Qt6::Test cicerone_warnings)
target_compile_definitions(cicerone_window_chrome_tests PRIVATE CICERONE_QM_DIR="${PROJECT_BINARY_DIR}/app")
add_dependencies(cicerone_window_chrome_tests release_translations)
add_test(NAME app.window_chrome
  COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:cicerone_window_chrome_tests>)
set_tests_properties(app.window_chrome PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config_chrome"
  TIMEOUT 120)

# The command-line tool over the real Intel log: every scan is counted.
add_test(NAME cli.replay_intel
  COMMAND cicerone-cli replay --log ${CICERONE_DATASETS_DIR}/intel/intel.clf --speed max)
set_tests_properties(cli.replay_intel PROPERTIES
  PASS_REGULAR_EXPRESSION "laser scans: +13631\n" TIMEOUT 120)
add_test(NAME cli.replay_missing_file COMMAND cicerone-cli replay --log /nonexistent/x.clf)
set_tests_properties(cli.replay_missing_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.simulate_museum COMMAND cicerone-cli simulate --sim museum --duration 20 --speed max)
set_tests_properties(cli.simulate_museum PROPERTIES
  PASS_REGULAR_EXPRESSION "laser: +200 messages" TIMEOUT 120)

# No Qt5 library may be loaded by any of our programs.
cicerone_check_no_qt5(cicerone cicerone-cli cicerone_app_tests)

# SLAM from the command line over the whole ACES log, with trajectory and map files.
add_test(NAME cli.slam_aces
  COMMAND cicerone-cli slam --log ${CICERONE_DATASETS_DIR}/aces/aces.clf
          --out ${CICERONE_ARTIFACTS_DIR}/aces.traj --map ${CICERONE_ARTIFACTS_DIR}/aces_map)
set_tests_properties(cli.slam_aces PROPERTIES
  PASS_REGULAR_EXPRESSION "laser scans: +7374\n.*loop closures: +[1-9][0-9]+\n" TIMEOUT 300)
add_test(NAME cli.slam_bad_option
  COMMAND cicerone-cli slam --log ${CICERONE_DATASETS_DIR}/aces/aces.clf --set no_such_key=1)
set_tests_properties(cli.slam_bad_option PROPERTIES WILL_FAIL TRUE)

# FOLLOW through the museum tour, headless, and the people command on a recorded scene.
add_test(NAME cli.simulate_follow_museum
  COMMAND cicerone-cli simulate --world museum --follow --duration 60
          --report ${CICERONE_ARTIFACTS_DIR}/follow_museum_60s.json)
set_tests_properties(cli.simulate_follow_museum PROPERTIES
  PASS_REGULAR_EXPRESSION "collisions 0\n" TIMEOUT 120)
add_test(NAME cli.people_record_scene
  COMMAND cicerone-cli simulate --world museum --follow --duration 60
          --record ${CICERONE_ARTIFACTS_DIR}/people_museum_60s.clf)
set_tests_properties(cli.people_record_scene PROPERTIES FIXTURES_SETUP people_scene TIMEOUT 120)
add_test(NAME cli.people_log
  COMMAND cicerone-cli people --log ${CICERONE_ARTIFACTS_DIR}/people_museum_60s.clf
          --out ${CICERONE_ARTIFACTS_DIR}/people_museum_60s_tracks.csv
          --truth ${CICERONE_ARTIFACTS_DIR}/people_museum_60s.clf.truth.csv)
set_tests_properties(cli.people_log PROPERTIES FIXTURES_REQUIRED people_scene
  PASS_REGULAR_EXPRESSION "laser scans: +600\n.*recall: +0\\.9" TIMEOUT 120)
add_test(NAME cli.people_missing_file COMMAND cicerone-cli people --log /nonexistent/x.clf --out /tmp/x.csv)
set_tests_properties(cli.people_missing_file PROPERTIES WILL_FAIL TRUE)

# --help works without a display.
add_test(NAME app.help_without_display COMMAND cicerone --help)
set_tests_properties(app.help_without_display PROPERTIES ENVIRONMENT "DISPLAY=;QT_QPA_PLATFORM="
  PASS_REGULAR_EXPRESSION "--sim, --world <world>")

# A scripted guided session on the museum's main tour (seed 1, deterministic): the tour
# finished, all 7 U-nodes made and each within 0.10 m of the truth (max printed as 0.0xx m),
# each with a full look-around (8 views, 8 images), a node at every turn. Spacing: at most one
# stretch outside what the rules allow (NOT the target of none: after a turn on the spot, a
# 3.02 m stretch; docs/ham.md). Enabled again in session 6, when the simulated walkers stopped
# tripping the tracker (a foot left behind at corners, visitors walking through her).
# With map completion after QUIT: the robot drives back to the R-nodes alone, without touching
# anything, and takes its 8 views there (all of them in every run measured; the drive is planned
# on the live map, whose publication is paced by the clock, so runs differ a little: two may be
# missed). Judged from the JSON report (tests/tools/ham_tour_check.py): how many R-nodes the
# robot makes depends on its path (19 until session 14, 18 since the body rule of session 15),
# so the counts are relative.
add_test(NAME cli.simulate_ham_museum
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/tools/ham_tour_check.py $<TARGET_FILE:cicerone-cli>
          ${CICERONE_ARTIFACTS_DIR}/ham_museum.json)
set_tests_properties(cli.simulate_ham_museum PROPERTIES PASS_REGULAR_EXPRESSION "all 12 checks passed" TIMEOUT 300)

# Seed 2: until session 11 a visitor took her identity in room E's narrow passage and the
# robot waited for him, until she came back for it and pressed FOLLOW again (since the
# simulated feet follow a creeping walker, session 12, she has not needed to). No collision,
# the tour finishes, every U-node within 0.1 m.
add_test(NAME cli.simulate_ham_museum_seed2
  COMMAND cicerone-cli simulate --world museum --ham --seed 2)
set_tests_properties(cli.simulate_ham_museum_seed2 PROPERTIES
  PASS_REGULAR_EXPRESSION "tour finished[^\n]*\n.*collisions 0\n.*curator came back: [0-9]+ times[^\n]*\n.*U-nodes: +7, position error mean 0\.0[0-9]+ m, max 0\.0[0-9]+ m\n"
  TIMEOUT 300)

# The guided tour is the same every time: the look-around and FOLLOW take messages in order.
add_test(NAME cli.simulate_ham_repeatable
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:cicerone-cli> -DOUT=${CICERONE_ARTIFACTS_DIR}
          -P ${PROJECT_SOURCE_DIR}/tests/tools/repeatable_run.cmake)
set_tests_properties(cli.simulate_ham_repeatable PROPERTIES TIMEOUT 300)

# Sessions (#8): kill -9 in the middle of a recorded guided tour, five times; each reopened
# session holds everything handed to the journal more than 1 s before the kill.
add_test(NAME cli.session_crash
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/tools/session_crash_test.py $<TARGET_FILE:cicerone-cli>
          ${CICERONE_ARTIFACTS_DIR}/session_crash 5)
set_tests_properties(cli.session_crash PROPERTIES
  PASS_REGULAR_EXPRESSION "5 of 5 rounds held everything older than 1 s" TIMEOUT 200)
# A 60 s guided session saved, then its map rebuilt from the journal alone.
add_test(NAME cli.session_record
  COMMAND ${CMAKE_COMMAND} -E rm -f ${CICERONE_ARTIFACTS_DIR}/museum60.cicerone
          ${CICERONE_ARTIFACTS_DIR}/museum60.cicerone-wal ${CICERONE_ARTIFACTS_DIR}/museum60.cicerone-shm)
set_tests_properties(cli.session_record PROPERTIES FIXTURES_SETUP museum60_clean)
add_test(NAME cli.session_simulate
  COMMAND cicerone-cli simulate --ham --duration 60 --session ${CICERONE_ARTIFACTS_DIR}/museum60.cicerone)
set_tests_properties(cli.session_simulate PROPERTIES FIXTURES_REQUIRED museum60_clean
  FIXTURES_SETUP museum60 PASS_REGULAR_EXPRESSION "session: +.*museum60.cicerone .[1-9][0-9]+ records" TIMEOUT 200)
add_test(NAME cli.session_rebuild
  COMMAND cicerone-cli session ${CICERONE_ARTIFACTS_DIR}/museum60.cicerone --verify --rebuild)
set_tests_properties(cli.session_rebuild PROPERTIES FIXTURES_REQUIRED museum60
  PASS_REGULAR_EXPRESSION "verify: +every page is sound.*rebuilt: +[0-9]+ records played.*trajectory [1-9][0-9]* poses, [1-9][0-9]* nodes; 0 records skipped"
  TIMEOUT 200)
add_test(NAME cli.replay_session
  COMMAND cicerone-cli replay --session ${CICERONE_ARTIFACTS_DIR}/museum60.cicerone --speed max)
set_tests_properties(cli.replay_session PROPERTIES FIXTURES_REQUIRED museum60
  PASS_REGULAR_EXPRESSION "laser scans: +600\n.*bad records: +0\n" TIMEOUT 120)
add_test(NAME cli.session_foreign_file COMMAND cicerone-cli session ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(cli.session_foreign_file PROPERTIES WILL_FAIL TRUE)
# The whole of #8 end to end: a guided tour recorded, killed with SIGKILL, reopened and rebuilt,
# exported to every format (each read back by a reader that is not ours) and packaged for an
# exhibition that headless Chromium shows with the labelled U-nodes.
add_test(NAME cli.session_end_to_end
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/tools/session_end_to_end.py $<TARGET_FILE:cicerone-cli>
          ${PROJECT_BINARY_DIR}/test-tools-npm ${CICERONE_ARTIFACTS_DIR}/session_end_to_end)
set_tests_properties(cli.session_end_to_end PROPERTIES PASS_REGULAR_EXPRESSION "\n0 failures" TIMEOUT 400)
# #7, first part: an image sequence registered pair by pair and blended into one mosaic; the
# files are checked by a script (H.txt: one line per pair), the bad inputs must fail by name.
set(CICERONE_GRAF_DIR ${CICERONE_DATASETS_DIR}/images/graf)
add_test(NAME cli.mosaic_graf
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:cicerone-cli> -DOUT_DIR=${CICERONE_ARTIFACTS_DIR}
          -DNAME=graf "-DIMAGES=${CICERONE_GRAF_DIR}/img1.png|${CICERONE_GRAF_DIR}/img2.png|${CICERONE_GRAF_DIR}/img3.png"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_mosaic.cmake)
set_tests_properties(cli.mosaic_graf PROPERTIES PASS_REGULAR_EXPRESSION "mosaic check: ok, 2 homographies"
  TIMEOUT 120)
add_test(NAME cli.mosaic_one_image
  COMMAND cicerone-cli mosaic ${CICERONE_GRAF_DIR}/img1.png --out ${CICERONE_ARTIFACTS_DIR}/one.png)
set_tests_properties(cli.mosaic_one_image PROPERTIES PASS_REGULAR_EXPRESSION "at least two images")
add_test(NAME cli.mosaic_not_an_image
  COMMAND cicerone-cli mosaic ${CICERONE_GRAF_DIR}/img1.png ${CICERONE_GRAF_DIR}/PROVENANCE.md
          --out ${CICERONE_ARTIFACTS_DIR}/bad.png)
set_tests_properties(cli.mosaic_not_an_image PROPERTIES PASS_REGULAR_EXPRESSION "PROVENANCE.md: not an image")
add_test(NAME cli.mosaic_no_overlap
  COMMAND cicerone-cli mosaic ${CICERONE_GRAF_DIR}/img1.png ${CICERONE_DATASETS_DIR}/images/boat/img1.png
          --out ${CICERONE_ARTIFACTS_DIR}/bad.png)
set_tests_properties(cli.mosaic_no_overlap PROPERTIES PASS_REGULAR_EXPRESSION "images 1 and 2 .* cannot be registered"
  TIMEOUT 60)
# #7, the direct method: the 60 s guided session (a copy) gets its floor plan, then its walls
# textured from its camera images; the textures go into a GLB model. A missing session fails.
set(CICERONE_TEXTURE60 ${CICERONE_ARTIFACTS_DIR}/texture60.cicerone)
add_test(NAME cli.texture_copy_session
  COMMAND ${CMAKE_COMMAND} -E copy ${CICERONE_ARTIFACTS_DIR}/museum60.cicerone ${CICERONE_TEXTURE60})
set_tests_properties(cli.texture_copy_session PROPERTIES FIXTURES_REQUIRED museum60 FIXTURES_SETUP texture60)
add_test(NAME cli.texture_floorplan
  COMMAND cicerone-cli floorplan --session ${CICERONE_TEXTURE60} --out ${CICERONE_ARTIFACTS_DIR}/texture60_plan.json)
set_tests_properties(cli.texture_floorplan PROPERTIES FIXTURES_REQUIRED texture60 FIXTURES_SETUP texture60_plan
  TIMEOUT 200)
add_test(NAME cli.texture_session
  COMMAND cicerone-cli texture --session ${CICERONE_TEXTURE60} --out ${CICERONE_ARTIFACTS_DIR}/texture60
          --model ${CICERONE_ARTIFACTS_DIR}/texture60/model.glb)
set_tests_properties(cli.texture_session PROPERTIES FIXTURES_REQUIRED texture60_plan
  PASS_REGULAR_EXPRESSION "faces: +[1-9][0-9]* textured of [1-9][0-9]* walls.*model: .*model.glb .[1-9][0-9]* walls textured"
  TIMEOUT 300)
add_test(NAME cli.texture_missing_session
  COMMAND cicerone-cli texture --session /nonexistent/x.cicerone --out ${CICERONE_ARTIFACTS_DIR}/texture_none)
set_tests_properties(cli.texture_missing_session PROPERTIES WILL_FAIL TRUE)

# Textured walls in the window (#7): the 60 s museum session with its plan, reopened for review,
# has its walls textured by the window's job (printed when done); its screenshot is kept.
if(TARGET cicerone)
  add_test(NAME app.texture_copy_session
    COMMAND ${CMAKE_COMMAND} -E copy ${CICERONE_TEXTURE60} ${CICERONE_ARTIFACTS_DIR}/texture60_window.cicerone)
  set_tests_properties(app.texture_copy_session PROPERTIES FIXTURES_REQUIRED texture60_plan
    FIXTURES_SETUP texture60_window)
  add_test(NAME app.texture_in_window
    COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:cicerone>
            --session-file ${CICERONE_ARTIFACTS_DIR}/texture60_window.cicerone --quit-when-textured
            --quit-after 240 --screenshot ${CICERONE_ARTIFACTS_DIR}/texture_window.png)
  set_tests_properties(app.texture_in_window PROPERTIES FIXTURES_REQUIRED texture60_window
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config"
    PASS_REGULAR_EXPRESSION "walls textured: [1-9][0-9]* faces" TIMEOUT 300)
endif()

# The survey tour goes through every room and along the corridor's east end: the whole museum's
# plan, scored against the world's walls (docs/floorplan.md). The wall figures after the best
# rigid fit leave out where SLAM put the map frame (its heading).
add_test(NAME cli.floorplan_museum_survey
  COMMAND cicerone-cli floorplan --sim museum --tour survey --out ${CICERONE_ARTIFACTS_DIR}/survey_plan.json)
set_tests_properties(cli.floorplan_museum_survey PROPERTIES
  PASS_REGULAR_EXPRESSION "tour finished.*p95 0\\.0[0-9][0-9] m\n.*after the best rigid fit: walls recovered worst (9[5-9]|100)\\.[0-9] %, all (9[5-9]|100)\\.[0-9] %; spurious 0,"
  TIMEOUT 120)
# The corner targets of issue #6 (median <= 0.05 m, p95 <= 0.15 m) on the tours that see the
# T junctions of the room walls only from one side (museum corridor) and the corridor world's
# one-way walk (the curator's legs ahead of the robot all the way).
add_test(NAME cli.floorplan_museum_corridor
  COMMAND cicerone-cli floorplan --sim museum --tour corridor --out ${CICERONE_ARTIFACTS_DIR}/corridor_plan.json)
add_test(NAME cli.floorplan_corridor_one_way
  COMMAND cicerone-cli floorplan --sim corridor --tour one_way --out ${CICERONE_ARTIFACTS_DIR}/one_way_plan.json)
set_tests_properties(cli.floorplan_museum_corridor cli.floorplan_corridor_one_way PROPERTIES
  PASS_REGULAR_EXPRESSION "tour finished.*error median 0\\.0[0-4][0-9] m, p95 0\\.(0[0-9][0-9]|1[0-4][0-9]) m\n.*spurious walls \\(> 0\\.5 m unexplained\\): 0;"
  TIMEOUT 120)
# The corridor tour: she turns back at the corridor's east end and walks past the robot.
add_test(NAME cli.simulate_follow_museum_corridor
  COMMAND cicerone-cli simulate --world museum --tour corridor --follow
          --report ${CICERONE_ARTIFACTS_DIR}/follow_museum_corridor.json)
set_tests_properties(cli.simulate_follow_museum_corridor PROPERTIES
  PASS_REGULAR_EXPRESSION "tour finished.*collisions 0\n.*curator switches 0 " TIMEOUT 120)
