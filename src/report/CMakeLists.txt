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
