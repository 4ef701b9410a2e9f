# npm packages installed at build time, from a committed package.json + package-lock.json, into
# the build tree (never the source tree, never at run time). `npm ci` reruns only when the lock
# file (or package.json) changes; FILES are copied beside node_modules (scripts that import the
# packages must sit there to find them); BUILD_OUTPUT files are made by `npm run build` there.
function(cicerone_npm_install target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "SOURCE_DIR;OUTPUT_DIR" "FILES;BUILD_OUTPUT")
  find_program(CICERONE_NPM npm)
  if(NOT CICERONE_NPM)
    message(WARNING "npm not found (setup.sh installs it): ${target} is not built")
    return()
  endif()
  set(stamp ${ARG_OUTPUT_DIR}/node_modules/.cicerone-npm-ci.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR}
    COMMAND ${CMAKE_COMMAND} -E copy ${ARG_SOURCE_DIR}/package.json
            ${ARG_SOURCE_DIR}/package-lock.json ${ARG_OUTPUT_DIR}
    COMMAND ${CICERONE_NPM} ci --prefix ${ARG_OUTPUT_DIR} --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${ARG_SOURCE_DIR}/package.json ${ARG_SOURCE_DIR}/package-lock.json
    COMMENT "npm ci for ${target}"
    VERBATIM)
  set(outputs ${stamp})
  foreach(file ${ARG_FILES})
    add_custom_command(
      OUTPUT ${ARG_OUTPUT_DIR}/${file}
      COMMAND ${CMAKE_COMMAND} -E copy ${ARG_SOURCE_DIR}/${file} ${ARG_OUTPUT_DIR}/${file}
      DEPENDS ${ARG_SOURCE_DIR}/${file} ${stamp}
      VERBATIM)
    list(APPEND outputs ${ARG_OUTPUT_DIR}/${file})
  endforeach()
  if(ARG_BUILD_OUTPUT)
    list(TRANSFORM ARG_BUILD_OUTPUT PREPEND ${ARG_OUTPUT_DIR}/ OUTPUT_VARIABLE built)
    add_custom_command(
      OUTPUT ${built}
      COMMAND ${CICERONE_NPM} run --prefix ${ARG_OUTPUT_DIR} --silent build
      DEPENDS ${outputs}
      COMMENT "npm run build for ${target}"
      VERBATIM)
    list(APPEND outputs ${built})
  endif()
  add_custom_target(${target} ALL DEPENDS ${outputs})
endfunction()
