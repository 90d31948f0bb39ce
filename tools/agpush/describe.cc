#include "agpush/cloud_file.h"
#include "agpush/command.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/base/csv.h"
#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/features/registry.h"
#include "agpush/pipeline/model/push_input.h"

#include <iostream>
#include <sstream>
#include <stdexcept>

namespace agpush::cli {
namespace {

const char* kHelp =
    "The descriptors of one object cloud and push (or --list, or --names NAME).\n"
    "The cloud is a segmented object in the table frame (PCD VIEWPOINT = camera pose);\n"
    "the trajectory is the fingertip, CSV 't,x,y,z'. Output: one row per descriptor,\n"
    "header 'descriptor,v0,...', values %.9g, to --out or stdout.\n";

Eigen::Vector3d ParseContact(const std::string& text) {
  const auto fields = base::SplitCsvLine(text);
  if (fields.size() != 3) throw std::invalid_argument("--contact: expected x,y,z, got '" + text + "'");
  Eigen::Vector3d c;
  for (int i = 0; i < 3; ++i) c[i] = base::ParseDouble(fields[static_cast<std::size_t>(i)], "--contact");
  return c;
}

}  // namespace

int RunDescribe(const std::vector<std::string>& argv) {
  Command command("describe", kHelp);
  CLI::App& app = command.app();
  std::string cloud_path, trajectory_path, contact_text, descriptors, out_path, names;
  bool list = false;
  app.add_option("--cloud", cloud_path, "segmented object cloud, PCD in the table frame");
  app.add_option("--trajectory", trajectory_path, "fingertip trajectory, CSV t,x,y,z");
  const CLI::Option* contact_option = app.add_option("--contact", contact_text, "x,y,z: the contact point p_c itself");
  const CLI::Option* descriptors_option =
      app.add_option("--descriptors", descriptors, "NAME[,NAME...] or paper (the 17 rows of Table II)");
  const CLI::Option* out_option = app.add_option("--out", out_path, "CSV file (written atomically); default stdout");
  const CLI::Option* names_option = app.add_option("--names", names, "print one feature name per line of NAME");
  app.add_flag("--list", list, "print every descriptor with its dims");
  if (!command.Parse(argv)) return 0;
  if (list) {
    for (const auto& line : features::DescriptorCatalogue()) std::cout << line << "\n";
    return 0;
  }
  if (names_option->count()) {
    for (const auto& n : features::FeatureNames(features::ParseDescriptorName(names))) std::cout << n << "\n";
    return 0;
  }
  Command::Require(descriptors_option);
  RefuseOutputOverInputs("describe", "--out", out_path, {{"--cloud", cloud_path}, {"--trajectory", trajectory_path}});
  const auto specs = features::ParseDescriptorList(descriptors);
  Command::Require(app.get_option("--cloud"));
  const features::ObjectCloud cloud = LoadCloudToDescribe(cloud_path);
  Command::Require(app.get_option("--trajectory"));
  const features::Trajectory trajectory = features::LoadTrajectoryCsv(trajectory_path);
  std::optional<Eigen::Vector3d> contact;
  if (contact_option->count()) contact = ParseContact(contact_text);

  features::DescriptorOptions options;
  const features::DescriptorInput input = pipeline::PreparePushInput(cloud, trajectory, contact, options);

  const std::vector<Eigen::VectorXf> rows = features::ComputeDescriptorsOrThrow(input, specs, options);
  int width = 0;
  for (const auto& r : rows) width = std::max(width, static_cast<int>(r.size()));
  std::ostringstream out;
  out << "descriptor";
  for (int i = 0; i < width; ++i) out << ",v" << i;
  out << "\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    out << specs[r].name;
    for (int i = 0; i < width; ++i) {
      out << ",";
      if (i < rows[r].size()) out << base::FormatG9(rows[r][i]);
    }
    out << "\n";
  }
  if (out_option->count()) {
    base::WriteFileAtomically(out_path, out.str());
    std::cerr << "agpush describe: wrote " << rows.size() << " descriptors to " << out_path << "\n";
  } else {
    std::cout << out.str();
  }
  return 0;
}

}  // namespace agpush::cli
