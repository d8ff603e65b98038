# report: self-contained offline HTML reports; Chart.js (Debian's libjs-chart.js) is inlined.
ontogeny_library(ontogeny_report
  SOURCES report.cc
  PRIVATE_LIBS ontogeny_core nlohmann_json::nlohmann_json)
# Where Chart.js is read from; $ONTOGENY_CHARTJS overrides it at run time.
target_compile_definitions(ontogeny_report PRIVATE
  ONTOGENY_CHARTJS_PATH="${ONTOGENY_CHARTJS_PATH}"
  ONTOGENY_VERSION="${PROJECT_VERSION}")

ontogeny_test(report_tests
  SOURCES tests/report_test.cc
  LIBS ontogeny_report ontogeny_core nlohmann_json::nlohmann_json)

# A report opened in headless Chromium (Debian's chromium): JavaScript errors, empty charts and a
# screenshot. Used by the browser tests (ctest -L browser) and scripts/report-screenshots.
ontogeny_library(ontogeny_report_browser
  SOURCES testing/browser_check.cc
  PRIVATE_LIBS nlohmann_json::nlohmann_json)
add_executable(ontogeny_report_check testing/report_check_main.cc)
target_link_libraries(ontogeny_report_check PRIVATE ontogeny_report_browser CLI11::CLI11)
set_target_properties(ontogeny_report_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
ontogeny_target_options(ontogeny_report_check)

ontogeny_test(report_browser_tests
  SOURCES tests/browser_check_test.cc
  LIBS ontogeny_report_browser ontogeny_report ontogeny_core
  LABELS browser)
