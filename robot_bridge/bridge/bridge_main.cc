// graspd-bridge: runs beside a robot cell, attaches to graspd and executes its
// pick jobs on the cell's arms and grippers (docs/architecture.md, robot_bridge/).
//   graspd-bridge --cell cell.yaml [--graspd HOST:PORT]
// SIGINT / SIGTERM stop the arms, end the stream and exit 0.

#include <csignal>
#include <cstdio>
#include <thread>

#include <CLI/CLI.hpp>

#include "robot_bridge/bridge/bridge_session.h"
#include "robot_bridge/bridge/cell/cell_config.h"

namespace {

volatile std::sig_atomic_t g_signal = 0;
void OnSignal(int signal) { g_signal = signal; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"graspd-bridge: robot cell bridge for graspd"};
  std::string cell_path, graspd_address;
  app.add_option("--cell", cell_path, "the cell file (YAML)")->required();
  app.add_option("--graspd", graspd_address, "graspd address (overrides graspd_address)");
  CLI11_PARSE(app, argc, argv);

  graspd::Result<graspd::bridge::CellConfig> cell = graspd::bridge::LoadCellConfig(cell_path);
  if (!cell.ok()) {
    std::fprintf(stderr, "graspd-bridge: %s\n", cell.error().ToString().c_str());
    return 2;
  }
  if (!graspd_address.empty()) cell->graspd_address = graspd_address;
  std::vector<std::unique_ptr<graspd::bridge::BridgeArm>> arms;
  for (const auto& arm_config : cell->arms) {
    auto arm = graspd::bridge::MakeUrBridgeArm(arm_config, *cell);
    if (!arm.ok()) {
      std::fprintf(stderr, "graspd-bridge: arm %s: %s\n", arm_config.name.c_str(),
                   arm.error().ToString().c_str());
      return 2;
    }
    arms.push_back(std::move(arm).value());
  }
  graspd::Result<graspd::bridge::GraspdLink> link = graspd::bridge::LoadGraspdLink(*cell);
  if (!link.ok()) {
    std::fprintf(stderr, "graspd-bridge: %s\n", link.error().ToString().c_str());
    return 2;
  }
  graspd::bridge::BridgeSession session(*cell, std::move(arms), std::move(link).value());
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::thread watcher([&] {
    while (g_signal == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    session.Stop();
  });
  std::fprintf(stderr, "graspd-bridge: robot %s with %zu arm(s), graspd at %s\n",
               cell->robot_name.c_str(), cell->arms.size(), cell->graspd_address.c_str());
  session.Run();
  if (g_signal == 0) g_signal = SIGTERM;
  watcher.join();
  std::fprintf(stderr, "graspd-bridge: stopped (%s)\n", session.status().last_event.c_str());
  return 0;
}
