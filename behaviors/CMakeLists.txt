# The run journal is SQLite (Debian: libsqlite3-dev), private to this module.
find_package(SQLite3 REQUIRED)

tandem_add_module(behaviors
  SOURCES
    src/divergence.cpp
    src/dry_run.cpp
    src/expectations.cpp
    src/eye_expectations.cpp
    src/journal.cpp
    src/journal_recorder.cpp
    src/plan_execution.cpp
    src/pose_expectations.cpp
    src/postconditions.cpp
    src/report.cpp
    src/sequencer.cpp
    src/task_config.cpp
  PUBLIC tandem_planner tandem_hw tandem_twin Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json SQLite::SQLite3)
