#include "agpush/command.h"
#include "agpush/output_paths.h"
#include "agpush/subcommands.h"

#include "agpush/pipeline/dataset/sample_picture.h"
#include "agpush/pipeline/dataset/sample_view.h"

#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace agpush::cli {

namespace {

// --out's extension chooses what show writes: a PNG picture or a 3-D view.
bool WritesHtml(const std::string& out) {
  const std::string extension = std::filesystem::path(out).extension().string();
  if (out.empty() || extension == ".png") return false;
  if (extension == ".html") return true;
  throw std::invalid_argument("show: --out " + out + ": " +
                              (extension.empty() ? "no extension" : "unknown extension '" + extension + "'") +
                              " (.png draws a picture, .html a 3-D view)");
}

}  // namespace

int RunShow(const std::vector<std::string>& argv) {
  Command command("show",
                  "Draws one sample (--id N): its depth image with the segmented cloud projected into it,\n"
                  "and a top-down view with the cloud, contact, push arrow, the object's path and final pose;\n"
                  "or (--sheet) the first samples of every label as small top-down views.\n"
                  "Panels a dataset has no data for are left out and named in the picture.\n"
                  "With --out X.html, the same as one web page with a 3-D view to turn around: the cloud by\n"
                  "height, the fingertip path, the object's pose over time on a slider (#t= in the address).\n");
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
  command.app().add_option("--out", out,
                           "the file to write: .png a picture, .html a 3-D view "
                           "(default show-<id>.png or sheet.png here)");
  if (!command.Parse(argv)) return 0;
  if (dir_option->count() == 0) {
    std::cout << command.app().help();
    return 1;
  }
  if (sheet == (id_option->count() > 0)) throw std::invalid_argument("show: give exactly one of --id N and --sheet");
  if (!sheet && per_label_option->count() > 0) throw std::invalid_argument("show: --per-label needs --sheet");
  if (sheet) sheet_options.Validate();
  const bool html = WritesHtml(out);
  RefuseOutputOverInputs("show", "--out", out, {{"DIR", dir, InputPath::Kind::kDataset}});

  const pipeline::Dataset dataset = pipeline::ReadDataset(dir);
  const pipeline::DatasetMeta meta = pipeline::ReadDatasetMeta(dataset.layout.DatasetYaml().string());
  if (out.empty()) out = sheet ? "sheet.png" : "show-" + pipeline::SampleId(id) + ".png";
  if (html && sheet) {
    pipeline::WriteViewHtml(out, pipeline::LabelSheetViewHtml(dataset, meta, sheet_options));
  } else if (html) {
    pipeline::WriteViewHtml(out, pipeline::SampleViewHtml(pipeline::ReadSampleContent(dataset, meta, id, false)));
  } else if (sheet) {
    pipeline::WritePicturePng(out, pipeline::DrawLabelSheet(dataset, meta, sheet_options));
  } else {
    pipeline::WritePicturePng(out, pipeline::DrawSamplePicture(pipeline::ReadSampleContent(dataset, meta, id)));
  }
  std::cout << out << "\n";
  return 0;
}

}  // namespace agpush::cli
