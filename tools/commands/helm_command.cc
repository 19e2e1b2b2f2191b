#include "tools/commands/helm_command.h"

#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <numbers>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "config/config.h"
#include "io/can_transport.h"
#include "io/n2k.h"
#include "tools/common/raw_terminal.h"
#include "tools/common/stop_signal.h"

namespace shipsim::tools {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
}  // namespace

int HelmMain(const HelmOptions& opt) {
  io::CanConfig cfg;
  if (!opt.scenario_file.empty()) {
    auto sc = config::LoadScenarioFile(opt.scenario_file);
    if (!sc) {
      for (const auto& d : sc.error()) std::fprintf(stderr, "%s\n", config::Format(d).c_str());
      return 2;
    }
    if (sc->can) cfg = *sc->can;
  }
  auto t = io::SocketCanTransport::Open(opt.interface, {});
  if (!t) {
    std::fprintf(stderr, "shipsim helm: --can %s: %s\n", opt.interface.c_str(), t.error().c_str());
    return 1;
  }
  io::CanTransport& bus = **t;
  InstallStopHandlers({}, /*restart=*/true);

  const bool scripted = opt.rudder_deg || opt.telegraph_rpm;
  RawTerminal term(isatty(STDIN_FILENO) != 0, /*alternate_screen=*/false);
  const bool interactive = !scripted && term.active();
  if (!scripted && !interactive) {
    std::fprintf(stderr, "shipsim helm: give --rudder and/or --telegraph, or run it on a terminal for the keyboard\n");
    return 2;
  }
  if (interactive) {
    std::fprintf(stderr, "helm: a/d rudder -/+ 5 deg, 0 midships, w/s telegraph +/- 10 rpm, x stop engine, q quit\n");
  }
  std::optional<double> rudder = opt.rudder_deg, rpm = opt.telegraph_rpm;
  if (interactive && !rudder) rudder = 0.0;
  const auto period = std::chrono::duration<double>(1.0 / opt.repeat_hz);
  const auto start = std::chrono::steady_clock::now();
  auto next = start;
  io::SensorValues fb;
  bool have_rudder = false, have_heading = false, have_rpm = false;
  uint64_t sent = 0, failed = 0;
  while (!StopFlag().load()) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start).count();
    if (opt.duration_s > 0 && elapsed >= opt.duration_s) break;
    if (!interactive && opt.duration_s <= 0 && sent > 0) break;  // arguments, no duration: one burst
    if (interactive) {
      char c;
      while (read(STDIN_FILENO, &c, 1) == 1) {
        if (c == 'q') StopFlag() = true;
        if (c == 'a') rudder = std::max(-35.0, *rudder - 5);
        if (c == 'd') rudder = std::min(35.0, *rudder + 5);
        if (c == '0') rudder = 0.0;
        if (c == 'w') rpm = rpm.value_or(0) + 10;
        if (c == 's') rpm = rpm.value_or(0) - 10;
        if (c == 'x') rpm = 0.0;
      }
    }
    if (now >= next) {
      can_frame f{};
      if (rudder && io::EncodeRudderOrderFrame(*rudder * kDeg, cfg, static_cast<uint8_t>(opt.source), &f)) {
        (bus.Send(f) == io::IoStatus::kOk ? sent : failed)++;
      }
      if (rpm && io::EncodeTelegraphOrderFrame(*rpm / 60.0, cfg, static_cast<uint8_t>(opt.source), &f)) {
        (bus.Send(f) == io::IoStatus::kOk ? sent : failed)++;
      }
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    }
    // feedback
    pollfd p{bus.fd(), POLLIN, 0};
    poll(&p, 1, 5);
    can_frame f;
    io::RxInfo info;
    while (bus.Receive(&f, &info) == io::IoStatus::kOk) {
      const auto id = io::ParseCanId(f.can_id);
      if (!id || id->source != cfg.source_address) continue;
      io::SensorValues v = fb;
      if (io::DecodeSensorFrame(*id, f, &v)) {
        fb = v;
        have_rudder |= id->pgn == io::kPgnRudder;
        have_heading |= id->pgn == io::kPgnVesselHeading;
        have_rpm |= id->pgn == io::kPgnEngineRapid;
      }
    }
    std::fprintf(stderr, "\rorder: rudder %s  telegraph %s | ship: rudder %s  heading %s  ROT %s  engine %s   ",
                 rudder ? fmt::format("{:+5.1f}°", *rudder).c_str() : "  -  ",
                 rpm ? fmt::format("{:+6.1f} rpm", *rpm).c_str() : "  -  ",
                 have_rudder ? fmt::format("{:+5.1f}°", fb.rudder_angle_rad / kDeg).c_str() : "  ?  ",
                 have_heading ? fmt::format("{:5.1f}°", fb.heading_rad / kDeg).c_str() : "  ?  ",
                 have_heading ? fmt::format("{:+5.2f}°/min", fb.rate_of_turn_radps / kDeg * 60).c_str() : "  ?  ",
                 have_rpm ? fmt::format("{:5.1f} rpm", fb.engine_rpm).c_str() : "  ?  ");
  }
  std::fprintf(stderr, "\nhelm: %llu frames sent, %llu not sent (queue full or interface down)\n",
               static_cast<unsigned long long>(sent), static_cast<unsigned long long>(failed));
  return 0;
}

CommandHandler AddHelmCommand(CLI::App* parent) {
  struct Parsed {
    HelmOptions helm;
    double rudder = 0, rpm = 0;
    CLI::Option *rudder_opt = nullptr, *rpm_opt = nullptr;
  };
  auto p = std::make_shared<Parsed>();
  CLI::App* c = parent->add_subcommand(
      "helm", "A helm on the CAN bus: send rudder and telegraph orders (arguments or keyboard), repeated so the "
              "simulator's watchdog stays fed, and print the rudder/heading/engine feedback read back");
  c->add_option("--can", p->helm.interface, "SocketCAN interface")->required();
  p->rudder_opt = c->add_option("--rudder", p->rudder, "rudder order [deg], + starboard")->check(CLI::Range(-90.0, 90.0));
  p->rpm_opt = c->add_option("--telegraph", p->rpm, "telegraph order: shaft speed [rpm], + ahead");
  c->add_option("--source", p->helm.source, "our NMEA 2000 source address")->check(CLI::Range(0, 251));
  c->add_option("--repeat", p->helm.repeat_hz, "order repetition rate [Hz]")->check(CLI::Range(0.1, 100.0));
  c->add_option("--duration", p->helm.duration_s, "keep sending for S seconds (default: one burst / until q)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--scenario", p->helm.scenario_file, "take the CAN settings from this scenario's can: section")
      ->check(CLI::ExistingFile);
  return {c, [p] {
            HelmOptions o = p->helm;  // the orders given, and only those
            if (*p->rudder_opt) o.rudder_deg = p->rudder;
            if (*p->rpm_opt) o.telegraph_rpm = p->rpm;
            return HelmMain(o);
          }};
}

}  // namespace shipsim::tools
