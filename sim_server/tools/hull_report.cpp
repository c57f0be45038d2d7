// hull_report: characterises the Heron M300 model and its frontseat chain from a fresh build.
// Prints top speed, time to 90 % of it, the turning circle at a fixed mix and a 90 deg heading
// step under the PID; writes each time series as CSV under --out.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <fmt/os.h>

#include "convoy/report/maneuvers.h"

namespace {

using convoy::report::Sample;

void write_csv(const std::filesystem::path& path, const std::vector<Sample>& rows) {
  auto out = fmt::output_file(path.string());
  out.print(
      "t_s,x_m,y_m,heading_deg,u_mps,v_mps,r_degps,zeta_left_pct,zeta_right_pct,"
      "desired_heading_deg\n");
  for (const Sample& s : rows) {
    out.print("{:.3f},{:.4f},{:.4f},{:.3f},{:.4f},{:.4f},{:.4f},{:.3f},{:.3f},{:.1f}\n", s.t_s,
              s.x_m, s.y_m, s.heading_deg, s.u_mps, s.v_mps, s.r_degps, s.zeta_left_pct,
              s.zeta_right_pct, s.desired_heading_deg);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Heron M300 hull report: step response, turning circle and heading step"};
  std::string out_dir = "out/hull_report";
  double dt_s = 0.02;
  double turn_thrust_pct = 60.0;
  double turn_mix = 0.5;
  double cruise_speed_mps = 1.2;
  std::string coriolis = "paper";
  bool check = false;
  app.add_option("--out", out_dir, "directory for the CSV time series")->capture_default_str();
  app.add_option("--dt", dt_s, "RK4 step in seconds")->capture_default_str();
  app.add_option("--turn-thrust", turn_thrust_pct, "zeta_d of the turning circle, percent")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100.0));
  app.add_option("--turn-mix", turn_mix, "mix m of the turning circle, (0, 1]")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1.0));
  app.add_option("--speed", cruise_speed_mps, "cruise speed of the heading step, m/s")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 2.0));
  app.add_option("--coriolis", coriolis, "C(v) form: paper or skew")
      ->capture_default_str()
      ->check(CLI::IsMember({"paper", "skew"}));
  app.add_flag("--check", check, "exit non-zero unless the top speed is in [1.7, 2.0] m/s");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\n", "hull_report", e.what());  // one line, not CLI11's two
    return 2;
  }

  try {
    convoy::hull::HeronParams params;
    params.coriolis = coriolis == "skew" ? convoy::hull::CoriolisForm::kSkewSymmetric
                                         : convoy::hull::CoriolisForm::kPaper;
    convoy::hull::IntegratorParams integrator{dt_s};
    integrator.validate();
    const convoy::hull::HeronHull hull(params);
    const convoy::frontseat::FrontseatParams fs_params;

    const auto surge = convoy::report::surge_step(hull, 100.0, dt_s, 60.0);
    const auto turn = convoy::report::turning_circle(hull, turn_thrust_pct, turn_mix, dt_s, 180.0);
    const auto step = convoy::report::heading_step(hull, fs_params, cruise_speed_mps, 90.0, 2.0,
                                                   dt_s, 60.0, 60.0);

    std::filesystem::create_directories(out_dir);
    const std::filesystem::path dir(out_dir);
    write_csv(dir / "surge_step.csv", surge.samples);
    write_csv(dir / "turning_circle.csv", turn.samples);
    write_csv(dir / "heading_step.csv", step.samples);

    fmt::print("Heron M300 hull report (RK4, dt {} s, C(v) {})\n", dt_s, coriolis);
    fmt::print("  thrust fit  F = {:.8f} z + {:.8f} z^2 N (z in %), limit {} N per thruster\n",
               params.thrust_fwd_lin_n_per_pct, params.thrust_fwd_quad_n_per_pct2,
               params.thrust_force_limit_n);
    fmt::print("  surge step (both thrusters 100 %)\n");
    fmt::print("    top speed                {:.3f} m/s  (closed form {:.3f} m/s)\n",
               surge.top_speed_mps, hull.steady_surge_speed_mps(100.0));
    fmt::print("    time to 90 % of top      {:.2f} s\n", surge.time_to_90pct_s);
    fmt::print("  turning circle (zeta_d {} %, mix {})\n", turn_thrust_pct, turn_mix);
    fmt::print("    diameter                 {:.2f} m\n", turn.diameter_m);
    fmt::print("    speed in the turn        {:.3f} m/s\n", turn.steady_speed_mps);
    fmt::print("    yaw rate                 {:.2f} deg/s\n", turn.steady_yaw_rate_degps);
    fmt::print("  heading step 0 -> 90 deg under the PID at {} m/s (kp {}, ki {}, kd {})\n",
               cruise_speed_mps, fs_params.heading_pid.kp, fs_params.heading_pid.ki,
               fs_params.heading_pid.kd);
    fmt::print("    rise time 10-90 %        {:.2f} s\n", step.rise_time_s);
    fmt::print("    overshoot                {:.2f} deg\n", step.overshoot_deg);
    if (step.settled) {
      fmt::print("    settling (+-{} deg)       {:.2f} s\n", step.band_deg, step.settling_time_s);
    } else {
      fmt::print("    settling (+-{} deg)       not settled within 60 s\n", step.band_deg);
    }
    fmt::print("  CSV time series in {}/\n", out_dir);

    if (check && !(surge.top_speed_mps >= 1.7 && surge.top_speed_mps <= 2.0)) {
      std::fprintf(stderr, "hull_report: top speed %.3f m/s outside [1.7, 2.0]\n",
                   surge.top_speed_mps);
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hull_report: %s\n", e.what());
    return 1;
  }
  return 0;
}
