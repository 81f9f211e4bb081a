// The paper's figures from a reproduction's runs, drawn offscreen: Fig. 5
// (k_d sweep), Figs. 6-8 (translational VF), Figs. 10-11 (pivot), renders of
// the set-up like Figs. 1, 4 and 9, and one short video per experiment.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <thread>
#include <ostream>
#include <string>
#include <vector>

namespace vfsim {


// What WritePaperFigures made, relative to the results folder, for REPORT.md.
struct FigureFiles {
  std::vector<std::pair<std::string, std::string>> figures;  // (caption, png)
  std::vector<std::pair<std::string, std::string>> videos;   // (caption, mp4)
};

// The figures of a reproduction, made while its runs run: from the moment it
// is made, up to `jobs` processes of `vfsim render` (this program, run
// again) render the set-up stills and the videos (they rerun the paper's
// scenarios, so they need no results); Finish then draws the plots
// from results_dir's runs (the first seed of each row), waits for the renders
// and moves results_dir/figures.part and videos.part into place. Destroyed
// without Finish (an interrupted reproduction, a failed run), it leaves the
// old figures as they were. The outputs are the same whatever `jobs` is.
class PaperFigures {
 public:
  PaperFigures(const std::string& results_dir, int jobs, const std::atomic<bool>* stop);
  ~PaperFigures();
  PaperFigures(const PaperFigures&) = delete;
  PaperFigures& operator=(const PaperFigures&) = delete;

  // Throws RenderError if this machine cannot render, or a render failed;
  // then nothing of it is left behind.
  FigureFiles Finish(std::ostream& log);

 private:
  void Render(std::size_t shot);
  void Join();

  std::string results_dir_, fig_tmp_, vid_tmp_;
  const std::atomic<bool>* stop_;
  std::vector<std::string> errors_;  // one per shot, in REPORT.md's order: why it failed, if it did (read after Join)
  std::atomic<std::size_t> next_{0};
  std::vector<std::thread> workers_;
};

}  // namespace vfsim
