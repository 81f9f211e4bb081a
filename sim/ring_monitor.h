// Whether the loop rings: how much of the commanded twist lies above the
// band a hand moves in. Voluntary motion lies below about 10 Hz and
// physiological tremor at 8-12 Hz; the admittance loop with a tool's inertia
// beyond the sensor oscillates higher (about 58 Hz for the pointer at
// c_U_angular 0.5 unfiltered). Each tick's commanded twist goes through a
// 4th-order Butterworth high-pass at `cutoff_hz`; the RMS of what passes, per
// block and per window of `window_s`, against a limit per block, says whether
// the loop rang: in more than half of the windows (a sustained oscillation,
// not the transient of a step in the command). The limits' defaults are 2 %
// of the controller's twist limits (0.1 m/s, 0.5 rad/s).
//
// Chatter is the same content counted window by window, against the command
// itself: a window chatters when a block's RMS above the cut-off passes its
// ring limit and more than `chatter_share` of that block's commanded RMS in
// the window (a buzz a hand on the handle feels, however brief). The worst
// such window (the largest share) is kept with its time and frequency.
#pragma once

#include "sim/filters.h"

namespace vfsim {

struct RingLimits {
  double cutoff_hz = 20;       // above voluntary motion and tremor, below the tick's Nyquist (100 Hz)
  double linear_mps = 0.002;   // RMS above the cut-off beyond this: the loop rang
  double angular_radps = 0.01;
  double window_s = 0.5;
  double chatter_share = 0.5;  // high-frequency RMS over the command's RMS, in a window, beyond which it chatters
};

struct ChatterRecord {
  long windows = 0;              // windows that chattered
  double t_s = -1;               // the worst one's start (s from the first tick), -1: none
  double frequency_hz = 0;       // its dominant component's zero-crossing frequency
  double hf_rms = 0;             // its RMS above the cut-off (m/s or rad/s)
  double command_rms = 0;        // the command's RMS in it (same unit)
  bool angular = false;          // which block: linear (m/s) or angular (rad/s)
  double share() const { return hf_rms / command_rms; }  // the worst window's, what "worst" ranks by
};

struct RingRecord {
  double hf_rms_linear_mps = 0;    // RMS of the commanded linear velocity above the cut-off
  double hf_rms_angular_radps = 0; // the same for the angular velocity
  double frequency_hz = 0;         // the oscillation's mean frequency (zero crossings) in the block
                                   // furthest past its limit, 0 with no ticks
  long windows = 0;                // windows of the run (the last may be partial)
  long ringing_windows = 0;        // those in which either block's RMS passed its limit
  bool rings = false;              // in more than half of the windows
  ChatterRecord chatter;
};

class RingMonitor {
 public:
  RingMonitor(const RingLimits& limits, double tick_rate_hz);
  // One tick's commanded twist [v; w] (any fixed frame).
  void Add(const Vec6& twist);
  RingRecord Record() const;

 private:
  RingLimits limits_;
  double tick_rate_hz_;
  Butterworth6 highpass_;
  long ticks_ = 0;
  long window_ticks_ = 1;  // ticks per window
  Vec6 sum_sq_ = Vec6::Zero();
  Vec6 window_sum_sq_ = Vec6::Zero();  // this window's so far
  Vec6 window_command_sq_ = Vec6::Zero();  // the command's own, this window
  Eigen::Matrix<long, 6, 1> window_crossings_ = Eigen::Matrix<long, 6, 1>::Zero();
  long window_count_ = 0;
  long windows_ = 0, ringing_windows_ = 0;  // the completed windows'
  ChatterRecord chatter_;                   // the completed windows'
  void CloseWindow(long* windows, long* ringing, ChatterRecord* chatter) const;
  Vec6 last_ = Vec6::Zero();
  Eigen::Matrix<long, 6, 1> crossings_ = Eigen::Matrix<long, 6, 1>::Zero();
};

}  // namespace vfsim
