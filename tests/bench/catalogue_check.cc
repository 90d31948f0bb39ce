// Checks every object of an imported catalogue (pipeline/catalogue/
// catalogue_check.h) and prints a table: per object its usable poses, the
// fewest points, the fewest valid of 20 random pushes, the largest placed
// tilt and the largest simplified-to-full cloud distance, then the problems.
//
//   catalogue_check CATALOGUE.yaml [SOURCE_DIR]
//
// SOURCE_DIR holds the objects' URDF folders the catalogue was imported from
// (../shared/data/household), for the simplification check.

#include "agpush/base/numbers.h"
#include "agpush/pipeline/catalogue/catalogue_check.h"
#include "agpush/pipeline/catalogue/urdf_object.h"
#include "agpush/sim/catalogue.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  using namespace agpush;
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: catalogue_check CATALOGUE.yaml [SOURCE_DIR]\n";
    return 2;
  }
  try {
    const sim::Catalogue catalogue = sim::LoadCatalogue(argv[1]);
    const auto start = std::chrono::steady_clock::now();
    std::printf("| object | usable poses | min points | min valid of 20 | max tilt [deg] | max cloud distance [mm] |\n"
                "|---|---|---|---|---|---|\n");
    int passed = 0, failed = 0, poses = 0;
    std::vector<std::string> problems;
    for (const auto& object : catalogue.objects) {
      std::string full;
      if (argc == 3) {
        const std::string urdf = std::string(argv[2]) + "/" + object.name + "/model.urdf";
        if (std::filesystem::exists(urdf)) full = pipeline::ReadUrdfObject(urdf).visual.path;
      }
      const auto checks = pipeline::CheckCatalogueObject(catalogue, object.name, full);
      int min_points = 1 << 30, min_valid = 1 << 30;
      double tilt = 0, distance = 0;
      for (const auto& c : checks) {
        min_points = std::min(min_points, c.points);
        min_valid = std::min(min_valid, c.valid_pushes);
        tilt = std::max(tilt, c.tilt_deg);
        if (!std::isnan(c.simplified_distance)) distance = std::max(distance, c.simplified_distance);
        for (const auto& p : c.problems) problems.push_back(c.object + " " + c.pose + ": " + p);
        (c.problems.empty() ? passed : failed) += 1;
      }
      poses += static_cast<int>(checks.size());
      if (checks.empty()) {
        std::printf("| %s | 0 | – | – | – | – |\n", object.name.c_str());
        continue;
      }
      std::printf("| %s | %zu | %d | %d | %.2f | %.2f |\n", object.name.c_str(), checks.size(), min_points, min_valid,
                  tilt, distance * 1000);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("\n%zu objects, %d usable poses: %d pass, %d fail (%.0f s)\n", catalogue.objects.size(), poses, passed,
                failed, seconds);
    for (const auto& p : problems) std::printf("- %s\n", p.c_str());
    return failed == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "catalogue_check: error: " << e.what() << "\n";
    return 1;
  }
}
