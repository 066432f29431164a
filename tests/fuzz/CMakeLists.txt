# libFuzzer harnesses, one per reader of outside input (issue 18): protocol (parse, controller,
# trial plan), display, results CSV, scene JSON, volume header, adaptive state, a photo's EXIF.
# They build only in a tree of their own configured by Clang with -DDEPTHCUE_FUZZ=ON
# (scripts/run-tests.sh does so when clang++ is installed), where every library is
# instrumented for libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer.
#
# Each ctest `fuzz:<target>` first replays the seed corpora (tests/fuzz/corpus/<target> and the
# bundled files of its kind) and then mutates them for DEPTHCUE_FUZZ_SECONDS, in a scratch
# corpus under the build folder; a crash, a leak of the sanitizers' kind, a timeout or more
# than 2 GB of memory fails the test and leaves the input beside it (crash-*, oom-*, ...).
set(DEPTHCUE_FUZZ_SECONDS 15 CACHE STRING "How long each fuzz test mutates its corpus")

set(fuzz_protocols ${PROJECT_SOURCE_DIR}/protocols/experiments)
set(fuzz_displays ${PROJECT_SOURCE_DIR}/protocols/displays)
set(fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# name  libraries  seed folders beyond corpus/<name>
set(fuzz_protocol_libs depthcue::experiments)
set(fuzz_protocol_seeds ${fuzz_protocols})
set(fuzz_display_libs depthcue::protocols)
set(fuzz_display_seeds ${fuzz_displays})
set(fuzz_csv_libs depthcue::results)
set(fuzz_csv_seeds ${PROJECT_SOURCE_DIR}/examples/results)
set(fuzz_scene_json_libs depthcue::stimuli)
set(fuzz_scene_json_seeds "")
set(fuzz_volume_header_libs depthcue::stimuli)
set(fuzz_volume_header_seeds "")
set(fuzz_adaptive_state_libs depthcue::experiments)
set(fuzz_adaptive_state_seeds "")
set(fuzz_photo_exif_libs depthcue::app)
set(fuzz_photo_exif_seeds "")

add_custom_target(depthcue_fuzz)
foreach(name protocol display csv scene_json volume_header adaptive_state photo_exif)
  set(exe depthcue_fuzz_${name})
  add_executable(${exe} fuzz_${name}.cpp)
  target_link_libraries(${exe} PRIVATE ${fuzz_${name}_libs})
  # The photo reader is private to the command line (experiments/app/src).
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/experiments/app/src)
  target_compile_definitions(${exe} PRIVATE
    DEPTHCUE_BUNDLED_PROTOCOLS="${fuzz_protocols}" DEPTHCUE_BUNDLED_DISPLAYS="${fuzz_displays}"
    DEPTHCUE_FUZZ_PROTOCOL="${CMAKE_CURRENT_SOURCE_DIR}/adaptive_state_protocol.xml")
  target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  add_dependencies(depthcue_fuzz ${exe})
  add_test(NAME fuzz:${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz_target.sh $<TARGET_FILE:${exe}>
      ${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${DEPTHCUE_FUZZ_SECONDS}
      ${fuzz_corpus}/${name} ${fuzz_${name}_seeds})
  set_tests_properties(fuzz:${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
