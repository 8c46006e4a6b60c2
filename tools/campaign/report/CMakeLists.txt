# mend_campaign_report: report.html and its SVG charts, from a campaign directory's files
# alone. No MuJoCo, OpenCV, GL or sim/.
add_library(mend_campaign_report
  record_digest.cc
  report.cc
  report_html.cc
  report_json.cc
  report_reader.cc
  falsify_report.cc
  report_sections.cc
  svg_axes.cc
  svg_chart.cc
)
target_include_directories(mend_campaign_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mend_campaign_report PUBLIC mend_campaign_io mend_campaign_summary)
