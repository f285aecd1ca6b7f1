# app_report: `rendu report` (image error against run time), `rendu compare` (screenshot tests), the error figures the viewer also shows, and the depth
# precision measure.
# The report's figure is a library of its own so that PLplot's include folder reaches that one file only.
add_library(app_report_plot STATIC report_plot.cpp)
target_include_directories(app_report_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(app_report_plot PRIVATE rendu::plplot rendu_warnings)

add_library(app_report STATIC
  compare.cpp
  depth_precision.cpp
  image_error.cpp
  report.cpp
  report_scenes.cpp
)
target_link_libraries(app_report PUBLIC app_cli app_render PRIVATE app_report_plot rendu_warnings)
