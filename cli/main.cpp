// tandem: plan and run human-aware manipulation tasks.
#include "commands.hpp"

#include <tandem/behaviors/journal.hpp>
#include <tandem/twin/input_error.hpp>

#include <exception>
#include <iostream>

namespace {

constexpr const char* kUsage =
    "usage: tandem <command> [options]\n"
    "\n"
    "commands:\n"
    "  run SCENARIO [--out DIR] [--seed N] [--asset-path DIR]... [--no-images] [--no-cache]\n"
    "      [--target twin|grpc://HOST:PORT|grpcs://HOST:PORT] [--token T] [--tls-root-cert PEM]\n"
    "      [--twin-first] [--journal FILE] [--resume FILE] [--divergence-tol RAD]\n"
    "      run the scenario's sequence against the target (default twin); write\n"
    "      DIR/report.json, DIR/report.html and one PNG per step from the human's eye;\n"
    "      --twin-first dry-runs each plan on a clone of the twin first; every step is\n"
    "      journaled in FILE (default DIR/journal.sqlite); --resume FILE continues its\n"
    "      newest interrupted run; object knowledge is cached in $TANDEM_CACHE_DIR\n"
    "      (default ~/.cache/tandem)\n"
    "  test PATH... [--out DIR] [--images] [--no-cache] [--twin-first] [--asset-path DIR]...\n"
    "      run every scenario (a file, or each *.yaml with a sequence: in a directory, sorted)\n"
    "      on the twin and check its expectations; one line per scenario, then a summary;\n"
    "      each run's output in DIR/<name>/ (default a new directory under the system temp);\n"
    "      pictures off unless --images; exit 1 when any scenario fails\n"
    "  history JOURNAL [--json]\n"
    "      list the runs of a run journal and their steps\n"
    "  render SCENARIO --from HUMAN|overview --out FILE.png [--width W] [--height H]\n"
    "      [--asset-path DIR]...\n"
    "      render the scenario's initial scene\n"
    "  inspect MESH [--mass KG] [--com X,Y,Z] [--json] [--png FILE] [--asset-path DIR]...\n"
    "      the object knowledge of one mesh: stable placements and grasps;\n"
    "      --png draws a sheet of them (like Fig. 3 of Pandey et al. 2012)\n"
    "  ik URDF --base LINK --tip LINK [--samples N] [--seed S] [--solver auto|analytic|numeric]\n"
    "      [--json] [--asset-path DIR]...\n"
    "      IK check on any arm: solve N random reachable poses from random seeds; report the\n"
    "      success rate, time per solve and worst errors (analytic for Panda-class arms)\n"
    "  serve-twin SCENARIO [--listen HOST:PORT] [--token T] [--noise SIGMA_M] [--seed S]\n"
    "      [--fault KIND=VALUE]... [--time-scale X] [--tls-cert PEM --tls-key PEM] [--asset-path DIR]...\n"
    "      [--state FILE]\n"
    "      serve the scenario's simulated robot over gRPC (tandem.hw.v1) until SIGINT/SIGTERM;\n"
    "      prints 'listening on HOST:PORT'; --listen defaults to 127.0.0.1:0 (a free port);\n"
    "      faults: drop=S, stall=S, latency=MS, slip=M, slip_azimuth=DEG\n"
    "      --state FILE keeps the simulated world across restarts (read on start, written after each call)\n"
    "  visibility SCENARIO --agent HUMAN --object OBJECT [--json] [--png FILE] [--asset-path DIR]...\n"
    "      how well HUMAN sees OBJECT at its pose in the scenario: score (object pixels over the\n"
    "      160x120 eye image), visible_fraction (unoccluded share), front_angle_deg, top_angle_deg\n"
    "      and ms (one scoring); --png draws the eye view with the object highlighted\n"
    "  pregrasp SCENARIO --object OBJ [--cost payload|joint:N] [--json] [--sweep N] [--compare-costs]\n"
    "      [--no-cache] [--asset-path DIR]...\n"
    "      the grasping posture for pre-grasp rotation of a handled object (Chang & Pollard):\n"
    "      the global pick and the refined posture; --sweep N counts liftable postures over N\n"
    "      initial orientations with direct grasping and with rotation; --compare-costs compares\n"
    "      the payload-margin optimum with the single-weakest-joint optimum\n"
    "  mightability SCENARIO --agent NAME|robot [--json] [--png FILE] [--ability see|reach]\n"
    "      [--asset-path DIR]...\n"
    "      the agent's Mightability maps: cells seen and reached at each effort level (cumulative);\n"
    "      --png draws the cells over the scene, coloured by effort (--ability picks the map)\n"
    "\n"
    "exit codes: 0 success, 1 run failed or expectations not met, 2 bad input\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "run") return tandem::cli::runCommand(args);
    if (command == "render") return tandem::cli::renderCommand(args);
    if (command == "inspect") return tandem::cli::inspectCommand(args);
    if (command == "history") return tandem::cli::historyCommand(args);
    if (command == "ik") return tandem::cli::ikCommand(args);
    if (command == "mightability") return tandem::cli::mightabilityCommand(args);
    if (command == "serve-twin") return tandem::cli::serveTwinCommand(args);
    if (command == "visibility") return tandem::cli::visibilityCommand(args);
    if (command == "pregrasp") return tandem::cli::pregraspCommand(args);
    if (command == "test") return tandem::cli::testCommand(args);
    std::cerr << "tandem: unknown command '" << command << "'\n" << kUsage;
    return 2;
  } catch (const tandem::cli::UsageError& e) {
    std::cerr << "tandem " << command << ": " << e.message << "\n" << kUsage;
    return 2;
  } catch (const tandem::twin::InputError& e) {
    std::cerr << "tandem: " << e.what() << "\n";
    return 2;
  } catch (const tandem::behaviors::JournalError& e) {
    std::cerr << "tandem: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tandem: error: " << e.what() << "\n";
    return 1;
  }
}
