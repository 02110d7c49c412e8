# Golden traces: every program in structures/ is traced by the real `phigs` binary and
# compared with its golden file (tests/golden/goldens.txt lists them). To regenerate after an
# intended change, run tests/golden/regenerate.sh BUILD_DIR and review the diff.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/goldens.txt lines REGEX "^[^#]")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
  list(POP_FRONT fields program golden)
  add_test(NAME Golden.${golden}
           COMMAND phigs check ${PROJECT_SOURCE_DIR}/structures/${program}.phs
                   --expect-trace ${CMAKE_CURRENT_SOURCE_DIR}/${golden} ${fields})
endforeach()
