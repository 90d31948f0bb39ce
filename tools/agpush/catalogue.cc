#include "agpush/command.h"
#include "agpush/output_paths.h"
#include "agpush/progress.h"
#include "agpush/subcommands.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/catalogue/catalogue_import.h"
#include "agpush/pipeline/catalogue/urdf_object.h"
#include "agpush/sim/catalogue.h"

#include <filesystem>
#include <iostream>

namespace agpush::cli {
namespace {

constexpr const char* kImportHelp =
    "Writes catalogue entries (sim/catalogue.h) for URDF objects: a URDF file, or a folder\n"
    "whose subfolders hold one each (an object is named after its folder). Mass is the\n"
    "volume of the closed visual mesh, or of the union of the collision pieces, times\n"
    "--density; resting poses come from random drops onto the table; a pose the\n"
    "segmentation cannot see at the default camera is listed but marked unusable.\n";

struct ImportFlags {
  std::vector<std::string> inputs, exclude;
  std::string out, mesh_dir, mass_from = "volume";
  pipeline::CatalogueImportOptions options;
};

void AddImportFlags(Command& command, ImportFlags* f) {
  pipeline::CatalogueImportOptions& o = f->options;
  command.app().add_option("URDF_OR_DIR", f->inputs, "URDF files or folders of them")->required();
  command.app().add_option("--out", f->out, "the catalogue YAML to write")->required();
  command.app().add_option("--density", o.density, "kg/m^3 (default 500: the YCB objects' range is about 200-1000)");
  command.app().add_option("--mass-from", f->mass_from, "volume (times --density) or urdf")
      ->check(CLI::IsMember({"volume", "urdf"}));
  command.app().add_option("--friction", o.friction, "the object-table coefficient written (default 0.4)");
  command.AddInteger("--drops", &o.poses.drops, "random drops per object (default 200)", 1, 100000);
  command.AddInteger("--seed", &o.poses.seed, "of the drops' orientations (default 1)");
  command.app().add_option("--min-pose-probability", o.poses.min_probability,
                           "raw share of the drops a pose needs (default 0.05)");
  command.app().add_option("--mesh-dir", f->mesh_dir,
                           "copy the meshes to DIR/<object>/ (visual simplified); default: reference them");
  command.AddInteger("--visual-triangles", &o.visual_triangles,
                     "with --mesh-dir: at most this many visual triangles, 0 = unchanged (default 3000)", 0, 10000000);
  command.app().add_option("--exclude", f->exclude, "object names to leave out")->delimiter(',');
}

// Every URDF of the inputs, once the output is known to replace none of them.
std::vector<std::string> FindInputUrdfs(const ImportFlags& f) {
  std::vector<std::string> urdfs;
  std::vector<InputPath> input_paths;
  for (const auto& in : f.inputs) {
    for (const auto& u : pipeline::FindUrdfs(in)) urdfs.push_back(u);
    input_paths.push_back({"URDF_OR_DIR", in, InputPath::Kind::kFile});
  }
  RefuseOutputOverInputs("catalogue import", "--out", f.out, input_paths);
  return urdfs;
}

pipeline::CatalogueImport ImportWithProgress(const std::vector<std::string>& urdfs,
                                             const pipeline::CatalogueImportOptions& options) {
  Progress progress("catalogue import", "objects", urdfs.size());
  pipeline::CatalogueImport imported = pipeline::ImportUrdfObjects(
      urdfs, options, [&](std::size_t done, std::size_t, const std::string& name) { progress.Update(done, name); });
  progress.Finish();
  return imported;
}

void ListSkipped(const pipeline::CatalogueImport& imported) {
  for (const auto& [name, reason] : imported.skipped) std::cerr << "  skipped " << name << ": " << reason << "\n";
}

// What is written must load (its mesh paths are relative to it): check a
// copy beside it before it replaces an earlier catalogue.
void WriteLoadableCatalogue(const std::string& out, const std::string& yaml) {
  const std::string checked = out + ".unchecked";
  base::WriteFileAtomically(checked, yaml);
  try {
    sim::LoadCatalogue(checked);
  } catch (...) {
    std::filesystem::remove(checked);
    throw;
  }
  std::filesystem::rename(checked, out);
}

void PrintImportSummary(const pipeline::CatalogueImport& imported) {
  std::size_t poses = 0, unusable = 0;
  for (const auto& obj : imported.objects) {
    poses += obj.spec.poses.size();
    unusable += obj.spec.poses.size() - obj.spec.UsablePoses().size();
  }
  std::cerr << "catalogue import: " << imported.objects.size() << " imported (" << poses << " poses, " << unusable
            << " unusable), " << imported.skipped.size() << " skipped\n";
  ListSkipped(imported);
}

int RunImport(const std::vector<std::string>& argv) {
  Command command("catalogue import", kImportHelp);
  ImportFlags flags;
  AddImportFlags(command, &flags);
  if (!command.Parse(argv)) return 0;
  pipeline::CatalogueImportOptions& o = flags.options;
  o.mass_from_urdf = flags.mass_from == "urdf";
  o.mesh_dir = flags.mesh_dir;
  o.exclude = flags.exclude;
  const std::vector<std::string> urdfs = FindInputUrdfs(flags);
  const std::string yaml_dir = std::filesystem::absolute(flags.out).lexically_normal().parent_path().string();
  EnsureWritableFolder("catalogue import", "--out", yaml_dir);
  const pipeline::CatalogueImport imported = ImportWithProgress(urdfs, o);
  if (imported.objects.empty()) {
    ListSkipped(imported);
    throw std::invalid_argument("catalogue import: no object imported (" + std::to_string(imported.skipped.size()) +
                                " skipped)");
  }
  std::string line = "agpush catalogue import";
  for (const auto& a : argv) line += " " + a;
  WriteLoadableCatalogue(flags.out, pipeline::FormatCatalogueYaml(imported, yaml_dir, line));
  PrintImportSummary(imported);
  std::cout << flags.out << "\n";
  return 0;
}

}  // namespace

int RunCatalogueImport(const std::vector<std::string>& args) { return RunImport(args); }

}  // namespace agpush::cli
