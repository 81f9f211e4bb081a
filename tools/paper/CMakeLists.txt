# vfsim_paper: the paper's reproduction. Its experiments as sweeps, the
# findings, REPORT.md and the figures and videos.
add_library(vfsim_paper
  paper_figures.cc
  paper_findings.cc
  paper_ledger.cc
  paper_posterior.cc
  paper_report.cc
  paper_runs.cc
)
target_compile_definitions(vfsim_paper PRIVATE VFSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vfsim_paper PUBLIC vfsim_calibration PRIVATE $<BUILD_INTERFACE:vfsim_warnings>)
set_target_properties(vfsim_paper PROPERTIES EXPORT_NAME paper)
