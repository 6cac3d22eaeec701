#pragma once
// The cleaning rules of the episode builder. Defaults and their comparison with Mobilise-D's
// walking-bout consensus: docs/episodes.md.

#include <array>

namespace insoled::core {

struct episode_rules {
  // Shortest run of each state, in seconds, that becomes an episode of its own (index: state
  // code). Shorter runs are absorbed by the episode around them.
  std::array<double, 3> min_duration_s{4.0, 3.0, 5.0};  // standing, walking, off feet
  // A run of another state shorter than this between two runs of the same state does not split
  // them (a pause inside a walk). A new state is confirmed after max(min_duration, merge_gap).
  double merge_gap_s = 3.0;
  // The open episode's state must hold this long after a run of others to end it as a pause;
  // shorter returns are flickers inside the other run. Longer than a classifier's flicker,
  // shorter than any real bout.
  double settle_s = 0.5;
  // Walking needs at least this many heel strikes (both feet) to be confirmed; 0: duration only.
  long min_walking_steps = 0;
  // Nominal sample period: the end of the last sample before a hole or the end of the stream.
  double sample_period_s = 0.01;
  // A jump between samples longer than this is a hole. A sample flagged gap_before (samples lost
  // on the link, a time step too short to be a hole) only restarts step detection.
  double max_sample_interval_s = 0.1;
  // A hole up to this long stays inside the episode (recorded as a gap and in gap_s); a longer
  // one closes the episode, cut short.
  double max_gap_inside_s = 3.0;
  // A foot counts a heel strike when its force sum rises to GRF_TH after having been below it for
  // at least this long (the swing). 0.1 s rejects chatter at the threshold; real swings last 0.3-0.5 s.
  double min_swing_s = 0.1;
};

}  // namespace insoled::core
