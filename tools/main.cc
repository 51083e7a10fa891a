// salient: plan cylinder landmarks for sonar EKF-SLAM. See README.md.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <opencv2/core.hpp>

#include "commands.h"
#include "salient/io/atomic_file.h"
#include "salient/io/error.h"

namespace salient::cli {
GlobalFlags& Globals() {
  static GlobalFlags flags;
  return flags;
}
}  // namespace salient::cli

int main(int argc, char** argv) {
  salient::InstallInterruptHandlers();
  // salient parallelises over whole runs and seeds (batch -j, verify and
  // survey -j). OpenCV's own TBB pool inside each raster call only spins on
  // the other core: measured on `batch run -j 1`, 40 % more CPU, no less wall.
  cv::setNumThreads(1);
  namespace cli = salient::cli;
  CLI::App app{"salient: sonar salient features, EKF-SLAM and cylinder placement planning"};
  app.set_version_flag("--version", std::string("salient ") + SALIENT_VERSION);
  app.add_flag("-q,--quiet", cli::Globals().quiet, "No progress output on stderr");
  app.require_subcommand(1);
  app.fallthrough();  // global flags (-q) may also follow the subcommand
  cli::AddSimulateCommand(app);
  cli::AddFeaturesCommand(app);
  cli::AddImportCommand(app);
  cli::AddSlamCommand(app);
  cli::AddMapCommand(app);
  cli::AddPlanCommand(app);
  cli::AddVerifyCommand(app);
  cli::AddSurveyCommand(app);
  cli::AddBatchCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const salient::InputError& e) {
    std::cerr << "salient: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "salient: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
