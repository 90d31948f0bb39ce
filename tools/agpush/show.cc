#include "agpush/command.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/pipeline/dataset/sample_picture.h"

#include <iostream>
#include <stdexcept>

namespace agpush::cli {

int RunShow(const std::vector<std::string>& argv) {
  Command command("show",
                  "Draws one sample (--id N): its depth image with the segmented cloud projected into it,\n"
                  "and a top-down view with the cloud, contact, push arrow, the object's path and final pose;\n"
                  "or (--sheet) the first samples of every label as small top-down views.\n"
                  "Panels a dataset has no data for are left out and named in the picture.\n");
  std::string dir, out;
  std::int64_t id = 0;
  bool sheet = false;
  pipeline::SheetOptions sheet_options;
  const CLI::Option* dir_option = command.app().add_option("DIR", dir, "the dataset folder");
  const CLI::Option* id_option = command.AddInteger("--id", &id, "the sample to draw (its index, e.g. 3; no default)", std::int64_t{0});
  command.app().add_flag("--sheet", sheet, "draw a grid of samples per label instead");
  const CLI::Option* per_label_option =
      command.AddInteger("--per-label", &sheet_options.per_label, "samples per label on the sheet (default 8)", 1,
                         pipeline::kMaxPerLabel);
  command.app().add_option("--out", out, "the PNG to write (default show-<id>.png or sheet.png here)");
  if (!command.Parse(argv)) return 0;
  if (dir_option->count() == 0) {
    std::cout << command.app().help();
    return 1;
  }
  if (sheet == (id_option->count() > 0)) throw std::invalid_argument("show: give exactly one of --id N and --sheet");
  if (!sheet && per_label_option->count() > 0) throw std::invalid_argument("show: --per-label needs --sheet");
  if (sheet) sheet_options.Validate();
  RefuseOutputOverInputs("show", "--out", out, {{"DIR", dir, InputPath::Kind::kDataset}});

  const pipeline::Dataset dataset = pipeline::ReadDataset(dir);
  const pipeline::DatasetMeta meta = pipeline::ReadDatasetMeta(dataset.layout.DatasetYaml().string());
  pipeline::Picture picture;
  if (sheet) {
    picture = pipeline::DrawLabelSheet(dataset, meta, sheet_options);
    if (out.empty()) out = "sheet.png";
  } else {
    picture = pipeline::DrawSamplePicture(pipeline::ReadSampleContent(dataset, meta, id));
    if (out.empty()) out = "show-" + pipeline::SampleId(id) + ".png";
  }
  pipeline::WritePicturePng(out, picture);
  std::cout << out << "\n";
  return 0;
}

}  // namespace agpush::cli
