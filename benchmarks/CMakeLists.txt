# benchmarks/: runners that print tables. They link the libraries and run peer solvers as programs.
find_package(fmt REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)

set(DISCERN_NETLIB_DIR "${PROJECT_SOURCE_DIR}/../shared/data/netlib" CACHE PATH
    "Default problem directory of discern_netlib_bench (the shared Netlib set)")

add_subdirectory(netlib)
if(TARGET discern_abstraction)
  add_subdirectory(abstraction)
endif()
if(TARGET discern_milp)
  add_subdirectory(miplib)
  add_subdirectory(sos1)
  add_subdirectory(differential)
endif()
if(TARGET discern_discrimination)
  add_subdirectory(discrimination)
  add_subdirectory(confirm)
endif()
if(TARGET discern_apps AND TARGET discern_discrimination)
  add_subdirectory(paper_tables)
endif()
