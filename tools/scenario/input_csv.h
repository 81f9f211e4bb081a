// input.csv: a hand's input recorded at the physics rate, as `vfsim live
// --record` writes it and `hand.replay: {file: ...}` reads it. Version 1:
//
//   # vfsim input.csv v1: the hand's wrench at the grip, base frame, one row per physics step of the run
//   step,t_s,fx_N,fy_N,fz_N,tx_Nm,ty_Nm,tz_Nm,mode
//   0,0,0.5,0,-1.25,0,0,0,autonomous
//   ...
//
// step counts the run's physics steps from 0, one row each, t_s = step dt of
// the model; the wrench is what acted on the handle (after the effort caps);
// mode is the law's mode the person had chosen (none, manual, autonomous,
// combined: the window's keys), which a replay switches to where it changes.
// Each number is the shortest text that reads back as the same double, so a
// replay repeats the session bit for bit.
#pragma once

namespace vfsim {

inline constexpr const char* kInputCsvVersionLine =
    "# vfsim input.csv v1: the hand's wrench at the grip, base frame, one row per physics step of the run";
inline constexpr const char* kInputCsvHeader = "step,t_s,fx_N,fy_N,fz_N,tx_Nm,ty_Nm,tz_Nm,mode";
// At most this long (10 minutes at 1538 Hz: 45 MB in memory).
inline constexpr long kInputCsvMaxRows = 1538L * 600;

}  // namespace vfsim
