# The studies: above scout::experiment and scout::learn, no installed headers
# (they are included as "studies/..." from the source tree).
add_library(scout_studies
  paper/published.cpp
  paper/designs.cpp
  paper/comparison.cpp
  paper/calibration.cpp
  paper/models.cpp
  paper/h4.cpp
  paper/beyond.cpp
  floorplans/floorplans.cpp
  generalize/generalize.cpp
  optimum/optimum_study.cpp
)
target_include_directories(scout_studies PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(scout_studies PUBLIC scout_experiment scout_experiment_learn scout_core
                      PRIVATE $<BUILD_INTERFACE:scout_warnings> scout_learn scout_optimum tomlplusplus::tomlplusplus
                              nlohmann_json::nlohmann_json)
