#include "world_options.hpp"

namespace scout::cli {

void addWorldOptions(CLI::App& cmd, run::RunParams& params) {
  cmd.add_option("-r,--radius", params.radius, "Sensor radius r [cells]")->capture_default_str();
  cmd.add_option("--sensor", params.sensor, "Sensor footprint: square, circle or laser")
      ->capture_default_str();
  cmd.add_flag("--occlusion", params.occlusion,
               "Line-of-sight occlusion (the laser always has it)");
  LaserParams& laser = params.laser;
  cmd.add_option("--range", laser.range, "laser: range [cells]")->capture_default_str();
  cmd.add_option("--fov", laser.fov, "laser: field of view [degrees]")->capture_default_str();
  cmd.add_option("--beams", laser.beams, "laser: number of beams")->capture_default_str();
  cmd.add_option("--range-noise", laser.range_noise,
                 "laser: standard deviation of each beam's range [cells] (0: none)")
      ->capture_default_str();
  cmd.add_option("--noise-seed", laser.noise_seed, "laser: seed of the range noise")
      ->capture_default_str();
  cmd.add_option("--connectivity", params.connectivity, "Motion model: 4 or 8")
      ->capture_default_str();
  cmd.add_option("--done-unexplored", params.done_unexplored,
                 "End rule: stop when at most this many free cells of C are unexplored "
                 "(0: when all of C is explored; the DungeonMaps literature uses 250 at 640 x 480)")
      ->capture_default_str();
}

}  // namespace scout::cli
