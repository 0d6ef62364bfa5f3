# install_find_package: bondc as a user gets it. Installs BUILD_DIR into a
# temporary prefix (stripped, as a package would be) and moves the prefix
# (the package must be relocatable); checks that no installed file names
# the source or build tree; simulates the plant with the installed bondc
# (which compiles it with the installed runtime headers); runs the
# installed `bondc run` on arm6_joint_hold.toml, copied with its model and URDF
# into a directory outside the repository, with a fresh per-user cache
# (XDG_CACHE_HOME), and checks its outputs and that neither they nor the
# cache name the trees; configures PROJECT_DIR (this directory) outside
# the repository with CMAKE_PREFIX_PATH=<prefix>, builds it and runs its
# program, whose output must equal REFERENCE's: the same probe.cpp built in
# the tree with the same compiler and flags, and the integration examples
# (examples/integration/), which check themselves. The temporary directory
# is removed on success and kept on failure.
foreach(var BUILD_DIR SOURCE_DIR PROJECT_DIR REFERENCE GENERATOR CXX BUILD_TYPE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_install_test.cmake needs -D${var}=...")
  endif()
endforeach()

set(tmp_root $ENV{TMPDIR})
if(NOT tmp_root)
  set(tmp_root /tmp)
endif()
string(RANDOM LENGTH 10 suffix)
set(tmp ${tmp_root}/bondc-install-test-${suffix})
set(staged ${tmp}/staged)
set(prefix ${tmp}/prefix)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc}); files kept in ${tmp}\n${out}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${staged} --strip)
file(RENAME ${staged} ${prefix})

# Fails when one of the files under `dir` names the source or build tree.
function(expect_no_tree_paths dir what)
  file(GLOB_RECURSE files LIST_DIRECTORIES false ${dir}/*)
  foreach(tree IN ITEMS ${SOURCE_DIR} ${BUILD_DIR})
    string(REGEX REPLACE "([][+.*?()^$|\\\\])" "\\\\\\1" pattern "${tree}")
    foreach(file IN LISTS files)
      file(STRINGS ${file} hits REGEX "${pattern}")
      if(hits)
        list(GET hits 0 hit)
        message(FATAL_ERROR "${what} ${file} refers to ${tree}: '${hit}'; files kept in ${tmp}")
      endif()
    endforeach()
  endforeach()
endfunction()

# No installed file may refer to the trees it came from.
expect_no_tree_paths(${prefix} "installed")
file(GLOB_RECURSE installed LIST_DIRECTORIES false ${prefix}/*)
set(size 0)
foreach(file IN LISTS installed)
  file(SIZE ${file} bytes)
  math(EXPR size "${size} + ${bytes}")
endforeach()
list(LENGTH installed count)
math(EXPR kib "${size} / 1024")
message("installed ${count} files, ${kib} KiB, none naming ${SOURCE_DIR} or ${BUILD_DIR}")

run("the installed bondc simulate" ${prefix}/bin/bondc simulate ${PROJECT_DIR}/oscillator.bg --input F=1.5
    --t-end 0.1 --dt-out 0.05 --out ${tmp}/oscillator.csv)

# A closed-loop run as a user starts it: a scenario, its model and URDF in
# a directory of their own, the installed bondc called by its path, a
# cache of its own (the compiled controller lands there), plots on (the
# installed plot script must be found; without matplotlib it only warns).
set(scenario_dir ${tmp}/scenario)
file(COPY ${PROJECT_DIR}/arm6_joint_hold.toml ${PROJECT_DIR}/arm6_joint_hold.bg ${PROJECT_DIR}/arm6.urdf
     DESTINATION ${scenario_dir})
run("the installed bondc run" ${CMAKE_COMMAND} -E chdir ${scenario_dir}
    ${CMAKE_COMMAND} -E env --unset=BONDC_PLOT_EXPERIMENT_SCRIPT XDG_CACHE_HOME=${tmp}/cache
    ${prefix}/bin/bondc run arm6_joint_hold.toml --out ${tmp}/run)
foreach(output IN ITEMS run.csv summary.md)
  if(NOT EXISTS ${tmp}/run/${output})
    message(FATAL_ERROR "the installed bondc run wrote no ${output}; files kept in ${tmp}\n${run_output}")
  endif()
endforeach()
file(GLOB_RECURSE cached LIST_DIRECTORIES false ${tmp}/cache/bondc/models/*)
if(NOT cached)
  message(FATAL_ERROR "the installed bondc run left nothing in the cache ${tmp}/cache; files kept in ${tmp}\n${run_output}")
endif()
expect_no_tree_paths(${tmp}/run "bondc run's output")
expect_no_tree_paths(${tmp}/cache "bondc run's cache")
message("the installed bondc run: exit 0, run.csv and summary.md written\n${run_output}")

string(TOUPPER "${BUILD_TYPE}" type)
set(configure ${CMAKE_COMMAND} -S ${PROJECT_DIR} -B ${tmp}/build -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CXX}
    "-DCMAKE_CXX_FLAGS=${CXX_BASE_FLAGS}" "-DCMAKE_CXX_FLAGS_${type}=${CXX_FLAGS}"
    -DCMAKE_PREFIX_PATH=${prefix})
if(MAKE_PROGRAM)
  list(APPEND configure -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
run("configuring the project" ${configure})
run("building the project" ${CMAKE_COMMAND} --build ${tmp}/build)
run("the installed build's probe" ${tmp}/build/probe)
set(installed_output "${run_output}")
run("the in-tree probe" ${REFERENCE})
if(NOT installed_output STREQUAL run_output)
  message(FATAL_ERROR "the installed build computes\n${installed_output}the tree computes\n${run_output}"
                      "files kept in ${tmp}")
endif()
message("${installed_output}same as the in-tree build")
foreach(example IN ITEMS franka_torque_callback fri_client_command ros2_control_update)
  run("the example ${example}" ${tmp}/build/${example})
  message("${run_output}")
endforeach()
file(REMOVE_RECURSE ${tmp})
