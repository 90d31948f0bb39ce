#include "agpush/pipeline/generation/generator.h"

#include "agpush/base/files.h"
#include "agpush/base/option_error.h"
#include "agpush/base/parallel.h"
#include "agpush/pipeline/dataset/consistency.h"
#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/meta.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/pipeline/dataset/feature_packs.h"
#include "agpush/pipeline/dataset/sample_source.h"
#include "agpush/pipeline/dataset/samples_writer.h"
#include "agpush/pipeline/evaluation/describe_sample.h"
#include "agpush/pipeline/generation/model_cache.h"
#include "agpush/pipeline/generation/sample.h"
#include "agpush/pipeline/version.h"
#include "agpush/sim/depth_renderer.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

namespace {

struct Context {
  const Scenario* scenario = nullptr;
  const sim::Catalogue* catalogue = nullptr;
  DatasetLayout layout;
  GenerateOptions options;
  SceneSettings scene;
  std::optional<sim::DepthPngOptions> depth_png;  ///< unset: no depth images
  std::vector<features::DescriptorSpec> specs;     ///< --features
  features::DescriptorOptions descriptor_options;  ///< the documented defaults
};

DatasetMeta MetaFor(const Scenario& s, const GenerateOptions& o, std::int64_t total) {
  DatasetMeta m;
  m.agpush_version = AgpushVersion();
  m.git_describe = AgpushGitDescribe();
  m.created = UtcTimestamp();
  m.scenario_file = s.source.empty() ? "" : fs::absolute(s.source).lexically_normal().string();
  m.scenario_yaml = ResolvedScenarioYaml(s);
  m.scenario_hash = ScenarioHash(s);
  m.seed = s.seed;
  m.count = total;
  m.shard_index = o.shard_index;
  m.shard_count = o.shard_count;
  m.layout = o.layout;
  m.shard_by_packs = o.layout == StorageLayout::kTar;
  if (!o.features.empty()) {
    for (const auto& spec : features::ParseDescriptorList(o.features)) m.features.push_back(spec.name);
    m.features_options = DescriptorOptionsKey(features::DescriptorOptions{});
  }
  if (o.layout == StorageLayout::kTar) m.pack_size = o.pack_size;
  m.depth = o.write_depth;
  if (o.write_depth) {
    m.depth_png_encoder = sim::DepthPngEncoderName();
    m.depth_png_level = o.png_compression;
  }
  const sim::CameraIntrinsics& k = s.camera.intrinsics;
  m.camera = DatasetMeta::Pinhole{k.width, k.height, k.fx, k.fy, k.cx, k.cy};
  return m;
}

// An exclusive flock on the dataset folder itself (no lock file, so the
// folder's contents stay exactly the dataset's), released when it goes.
class FolderLock {
 public:
  FolderLock(const std::string& dir, bool wait) : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY)) {
    if (fd_ < 0) throw std::runtime_error(dir + ": cannot open: " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
    if (errno == EWOULDBLOCK && wait && ::flock(fd_, LOCK_EX) == 0) return;
    ::close(fd_);
    throw std::runtime_error(dir + ": another agpush process is generating into this folder");
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

// A killed run leaves the temporary files of the samples it had in flight:
// all of them lie in the buckets from the first sample not yet committed on,
// but for dataset.yaml's, which lies in the root, a pack being rebuilt and
// the stored features' files.
void RemoveStaleTemporaries(const DatasetLayout& layout, std::int64_t first_index) {
  std::error_code ec;
  std::vector<fs::path> dirs = {layout.root, layout.PacksDir()};
  if (fs::is_directory(layout.root / "features", ec)) {
    for (const auto& d : fs::directory_iterator(layout.root / "features", ec)) dirs.push_back(d.path());
  }
  for (const fs::path& dir : dirs) {
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& f : fs::directory_iterator(dir, ec)) {
      if (f.is_regular_file(ec) && f.path().filename().string().find(".tmp.") != std::string::npos) fs::remove(f.path(), ec);
    }
  }
  const std::string first_bucket = SampleBucket(first_index);
  for (const char* kind : {"clouds", "trajectories", "poses", "depth"}) {
    const fs::path dir = layout.root / kind;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& bucket : fs::directory_iterator(dir, ec)) {
      if (bucket.path().filename().string() < first_bucket) continue;
      for (const auto& f : fs::directory_iterator(bucket.path(), ec)) {
        if (f.path().filename().string().find(".tmp.") != std::string::npos) fs::remove(f.path(), ec);
      }
    }
  }
}

void CountRow(const SampleRow& row, GenerateProgress* p) {
  ++p->done;
  const int c = row.valid() ? sim::ClassLabelIndex(row.label) : -1;
  if (c >= 0) ++p->labels[static_cast<std::size_t>(c)];
  else ++p->invalid;
}

}  // namespace

void ConfigureRasterizerOnce() {
  static std::once_flag rasterizer_once;
  std::call_once(rasterizer_once, [] {
    try {
      sim::ConfigureRasterizerThreads(0);
    } catch (const std::logic_error&) {
      // A renderer already exists in this process (e.g. a test): keep its setting.
    }
  });
}

void GenerateProfile::Add(const GenerateProfile& o) {
  setup += o.setup;
  physics += o.physics;
  render += o.render;
  depth_png += o.depth_png;
  back_project += o.back_project;
  segment += o.segment;
  cloud_pcd += o.cloud_pcd;
  csv += o.csv;
  describe += o.describe;
}

void GenerateOptions::Validate() const {
  if (out_dir.empty()) throw base::OptionError::Missing({"GenerateOptions", "out_dir"}, "generate");
  if (jobs < 0) throw base::OptionError({"GenerateOptions", "jobs"}, "must be >= 0, got " + std::to_string(jobs), "generate");
  if (shard_count < 1) throw std::invalid_argument("generate: shard count must be >= 1, got " + std::to_string(shard_count));
  if (shard_index < 0 || shard_index >= shard_count) {
    throw std::invalid_argument("generate: shard " + std::to_string(shard_index) + "/" + std::to_string(shard_count) +
                                " is out of range: the index must be in [0, " + std::to_string(shard_count) + ")");
  }
  if (count && *count <= 0) throw base::OptionError({"GenerateOptions", "count"}, "must be > 0, got " + std::to_string(*count), "generate");
  ToString(layout);  // throws for a value outside the enum
  if (!features.empty()) {
    try {
      features::ParseDescriptorList(features);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("generate: GenerateOptions::features: ") + e.what());
    }
  }
  if (pack_size < 1 || pack_size > kMaxSamplesPerPack) {
    throw std::invalid_argument("generate: GenerateOptions::pack_size must be in [1, " + std::to_string(kMaxSamplesPerPack) +
                                "], got " + std::to_string(pack_size));
  }
  // The files layout's stored features come in packs of its buckets.
  if (layout != StorageLayout::kTar && pack_size != kSamplesPerPack) {
    throw std::invalid_argument("generate: the pack size (--pack-size) applies to the tar layout only");
  }
  if (png_compression < 0 || png_compression > 9)
    throw base::OptionError({"GenerateOptions", "png_compression"}, "must be in [0, 9], got " + std::to_string(png_compression), "generate");
}

namespace {

// The samples the run covers: the scenario's, or its first options.count.
std::int64_t TotalSamples(const Scenario& scenario, const GenerateOptions& options) {
  const std::int64_t total = scenario.count();
  if (!options.count) return total;
  if (!scenario.mixture && *options.count > total) {
    throw base::OptionError({"GenerateOptions", "count"},
                            std::to_string(*options.count) + " exceeds the " + std::to_string(total) + " samples scenario '" +
                                scenario.name + "' arranges",
                            "generate");
  }
  return *options.count;
}

// What every sample of the run shares, checked once.
Context MakeContext(const Scenario& scenario, const sim::Catalogue& catalogue, const GenerateOptions& options) {
  Context c;
  c.scenario = &scenario;
  c.catalogue = &catalogue;
  c.layout.root = options.out_dir;
  c.layout.pack_size = options.pack_size;
  c.options = options;
  c.scene = SceneSettingsFor(scenario);
  if (options.write_depth) c.depth_png = sim::DepthPngOptions{options.png_compression};
  if (!options.features.empty()) c.specs = features::ParseDescriptorList(options.features);
  return c;
}

void OpenDatasetFolder(const DatasetLayout& layout) {
  const std::string dir = layout.root.string();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw std::runtime_error(dir + ": cannot create the output directory" + (ec ? ": " + ec.message() : std::string()));
  }
}

// A new folder gets dataset.yaml; an existing one must hold this same dataset
// (it is then resumed).
void CheckOrWriteMeta(const DatasetLayout& layout, const DatasetMeta& meta) {
  if (!fs::exists(layout.DatasetYaml())) {
    WriteDatasetMeta(layout.DatasetYaml().string(), meta);
    return;
  }
  const std::string diff = ReadDatasetMeta(layout.DatasetYaml().string()).DifferenceFrom(meta);
  if (!diff.empty()) {
    throw std::runtime_error(layout.root.string() + " holds another dataset (" + diff +
                             "); use an empty folder, or the same scenario, seed, count and shard to resume");
  }
}

// A committed row whose files were lost (deleted, a disk restored from an
// older copy) would leave a dataset that resumes as complete but fails
// inspect.
bool HasItsFiles(const DatasetLayout& layout, const SampleRow& row, bool depth) {
  std::error_code ec;
  for (SampleFile f : RequiredFiles(row, depth)) {
    if (!fs::is_regular_file(layout.File(row.index, f), ec)) return false;
  }
  return true;
}

// Simulates committed samples again, on the worker pool, and hands each
// one's encoded files to `keep`: a sample depends only on (scenario, seed,
// index), so they are the bytes first written.
void Resimulate(const Context& c, const std::vector<const SampleRow*>& rows,
                const std::function<void(std::size_t, std::vector<EncodedFile>&&)>& keep) {
  ModelCache models(*c.catalogue);
  const auto n = static_cast<std::int64_t>(rows.size());
  std::vector<std::unique_ptr<sim::DepthRenderer>> renderers(static_cast<std::size_t>(base::ResolveJobs(c.options.jobs, n)));
  base::ParallelForWorkers(n, c.options.jobs, [&](std::int64_t k, int worker) {
    const SampleRow& row = *rows[static_cast<std::size_t>(k)];
    auto& renderer = renderers[static_cast<std::size_t>(worker)];
    if (!renderer) renderer = std::make_unique<sim::DepthRenderer>(c.scene.intrinsics);
    const SimulatedSample sample = SimulateSample(*c.scenario, *c.catalogue, c.scene, row.index, &models, renderer.get());
    if (sample.row.label != row.label || sample.row.points != row.points || sample.row.status != row.status) {
      throw std::runtime_error(c.layout.SamplesCsv().string() + ": sample " + SampleId(row.index) +
                               " lacks files, and simulating it again gives another row (" +
                               std::to_string(sample.row.points) + " points, samples.csv says " +
                               std::to_string(row.points) + "); this build cannot restore it");
    }
    keep(static_cast<std::size_t>(k), EncodeSampleFiles(sample, c.depth_png));
  });
}

// Returns how many samples it restored.
std::int64_t RestoreMissingFiles(const Context& c, const std::vector<SampleRow>& committed) {
  std::vector<const SampleRow*> missing;
  for (const SampleRow& row : committed) {
    if (!HasItsFiles(c.layout, row, c.depth_png.has_value())) missing.push_back(&row);
  }
  Resimulate(c, missing, [&](std::size_t k, std::vector<EncodedFile>&& files) {
    WriteSampleFiles(c.layout, missing[k]->index, files);
  });
  return static_cast<std::int64_t>(missing.size());
}

// The tar layout's resume: every pack with committed rows is cut back to
// their members (a killed run's torn or uncommitted tail goes), finished
// when all its samples are in, and written again from its rows when it
// lost members. Returns where the appender continues, and counts the
// samples restored.
struct PackResume {
  std::int64_t pack = -1;
  std::uint64_t offset = 0;
  std::int64_t restored = 0;
};

PackResume PreparePacks(const Context& c, const IndexSequence& sequence, const std::vector<SampleRow>& committed) {
  PackResume resume;
  for (const PackCheck& check : CheckPacks(c.layout, sequence, committed, c.depth_png.has_value())) {
    const fs::path path = c.layout.Pack(check.pack);
    if (!check.problem.empty()) {
      std::vector<const SampleRow*> rows;
      for (const SampleRow& row : committed) {
        if (c.layout.PackOf(row.index) == check.pack) rows.push_back(&row);
      }
      // A pack's worth of members in memory (about 150 MB with depth): the
      // price of rebuilding it in id order, paid only for a damaged pack.
      std::vector<std::vector<PackMember>> members(rows.size());
      Resimulate(c, rows, [&](std::size_t k, std::vector<EncodedFile>&& files) {
        members[k] = PackMembersOf(rows[k]->index, std::move(files));
      });
      const fs::path tmp = base::TemporaryPathFor(path.string());
      {
        PackWriter writer(tmp, 0);
        for (const auto& sample : members) {
          for (const PackMember& m : sample) writer.Append(m);
        }
        if (check.all_committed) writer.Finish();
      }
      fs::rename(tmp, path);
      base::NoteFileWrite();
      resume.restored += static_cast<std::int64_t>(rows.size());
      if (!check.all_committed) resume = {check.pack, fs::file_size(path), resume.restored};
    } else if (check.all_committed) {
      if (!check.finished) PackWriter(path, check.keep_bytes).Finish();
    } else {
      resume.pack = check.pack;
      resume.offset = check.keep_bytes;
    }
  }
  return resume;
}

// --features: the descriptors of a valid sample as a reader will load it,
// from its encoded files (the PCD keeps 6 digits of VIEWPOINT and float
// points), never from the in-memory doubles. Empty for an invalid sample.
std::vector<DescriptorResult> DescribeEncoded(const Context& c, const SampleRow& row, const std::vector<EncodedFile>& files,
                                              GenerateProfile* profile) {
  if (c.specs.empty() || !row.valid()) return {};
  const auto start = std::chrono::steady_clock::now();
  const auto bytes = [&](SampleFile f) -> const std::string& {
    for (const EncodedFile& e : files) {
      if (e.file == f) return e.bytes;
    }
    throw std::logic_error("sample " + SampleId(row.index) + " is valid but has no " + MemberName(row.index, f));
  };
  const std::string id = SampleId(row.index);
  const auto cloud = features::ParseObjectCloud(bytes(SampleFile::kCloud), "sample " + id + " cloud");
  const auto trajectory = features::ParseTrajectoryCsv(bytes(SampleFile::kTrajectory), "sample " + id + " trajectory");
  auto results = DescribeSample(cloud, trajectory, c.specs, c.descriptor_options);
  profile->describe += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return results;
}

// A resume's committed samples whose feature packs are not yet stored, from
// their files on disk (as restored above), handed to the appender in order.
void DescribeCommitted(const Context& c, const IndexSequence& sequence, const std::vector<SampleRow>& committed,
                       FeatureAppender* appender) {
  const std::int64_t first = appender->FirstIncompletePosition();
  const auto n = static_cast<std::int64_t>(committed.size()) - first;
  if (n <= 0) return;
  const SampleSource source(c.layout, c.options.layout);
  std::vector<std::vector<DescriptorResult>> results(static_cast<std::size_t>(n));
  base::ParallelFor(n, c.options.jobs, [&](std::int64_t k) {
    const SampleRow& row = committed[static_cast<std::size_t>(first + k)];
    if (!row.valid()) return;
    results[static_cast<std::size_t>(k)] =
        DescribeSample(source.Cloud(row.index), source.Trajectory(row.index), c.specs, c.descriptor_options);
  });
  for (std::int64_t k = 0; k < n; ++k) {
    if (committed[static_cast<std::size_t>(first + k)].index != sequence.at(first + k)) {
      throw std::logic_error("DescribeCommitted: samples.csv is not the sequence's prefix");
    }
    appender->Append(first + k, results[static_cast<std::size_t>(k)]);
  }
}

// Generates the sequence's samples not yet committed, on the worker pool:
// one renderer per worker slot, rows committed in id order by the writer.
void GenerateSamples(const Context& c, const IndexSequence& sequence, const sim::Catalogue& catalogue,
                     SamplesWriter* writer, GenerateSummary* summary, const GenerateCallback& progress) {
  ModelCache models(catalogue);
  std::mutex summary_mutex;
  std::vector<std::unique_ptr<sim::DepthRenderer>> renderers(
      static_cast<std::size_t>(base::ResolveJobs(c.options.jobs, sequence.count)));
  base::ParallelForWorkers(sequence.count, c.options.jobs, [&](std::int64_t k, int worker) {
    if (writer->IsCommitted(k)) return;
    auto& renderer = renderers[static_cast<std::size_t>(worker)];
    if (!renderer) renderer = std::make_unique<sim::DepthRenderer>(c.scene.intrinsics);
    GenerateProfile profile;
    const SimulatedSample sample =
        SimulateSample(*c.scenario, *c.catalogue, c.scene, sequence.at(k), &models, renderer.get(), &profile);
    std::vector<EncodedFile> files = EncodeSampleFiles(sample, c.depth_png, &profile);
    std::vector<DescriptorResult> described = DescribeEncoded(c, sample.row, files, &profile);
    std::vector<PackMember> members;
    if (c.options.layout == StorageLayout::kTar) members = PackMembersOf(sample.row.index, std::move(files));
    else WriteSampleFiles(c.layout, sample.row.index, files, &profile);
    const SampleRow& row = sample.row;
    const auto commit = std::chrono::steady_clock::now();
    writer->Complete(row, std::move(members), std::move(described));
    profile.csv += std::chrono::duration<double>(std::chrono::steady_clock::now() - commit).count();
    std::lock_guard<std::mutex> lock(summary_mutex);
    summary->profile.Add(profile);
    CountRow(row, &summary->progress);
    if (!row.valid()) ++summary->invalid_reasons[sim::ToString(row.reason)];
    if (progress) progress(summary->progress);
  });
}

}  // namespace

GenerateSummary GenerateDataset(const Scenario& scenario_in, const GenerateOptions& options,
                                const GenerateCallback& progress) {
  options.Validate();
  const auto start = std::chrono::steady_clock::now();
  Scenario scenario = scenario_in;
  if (options.seed) scenario.seed = *options.seed;
  const std::int64_t total = TotalSamples(scenario, options);
  const sim::Catalogue catalogue = sim::LoadCatalogue(scenario.catalogue);
  const Context c = MakeContext(scenario, catalogue, options);
  const DatasetMeta meta = MetaFor(scenario, options, total);
  OpenDatasetFolder(c.layout);
  const FolderLock lock(options.out_dir, options.wait_for_lock);
  CheckOrWriteMeta(c.layout, meta);

  const IndexSequence sequence = ShardIds(meta);
  const bool tar = options.layout == StorageLayout::kTar;
  // The writer recovers samples.csv (a torn line, pending rows) first, so
  // the packs are checked against the rows that really are committed.
  std::unique_ptr<PackAppender> packs;
  if (tar) packs = std::make_unique<PackAppender>(c.layout, sequence);
  std::unique_ptr<FeatureAppender> stored;
  if (!c.specs.empty()) stored = std::make_unique<FeatureAppender>(c.layout, sequence, FeatureStoresOf(c.specs));
  SamplesWriter writer(c.layout, sequence, UsesProceduralObjects(*c.scenario, catalogue), packs.get(), stored.get());
  if (writer.next_position() < sequence.count) RemoveStaleTemporaries(c.layout, sequence.at(writer.next_position()));
  GenerateSummary summary;
  summary.progress.total = sequence.count;
  const std::vector<SampleRow> committed = ReadSamplesCsv(c.layout.SamplesCsv().string());
  for (const auto& row : committed) CountRow(row, &summary.progress);
  summary.resumed = summary.progress.done;
  ConfigureRasterizerOnce();
  if (tar) {
    const PackResume resume = PreparePacks(c, sequence, committed);
    summary.restored = resume.restored;
    packs->ResumeAt(resume.pack, resume.offset);
  } else {
    summary.restored = RestoreMissingFiles(c, committed);
  }
  if (stored) DescribeCommitted(c, sequence, committed, stored.get());
  GenerateSamples(c, sequence, catalogue, &writer, &summary, progress);
  if (writer.next_position() != sequence.count) {
    throw std::runtime_error(c.layout.SamplesCsv().string() + ": only " + std::to_string(writer.next_position()) + " of " +
                             std::to_string(sequence.count) + " rows were written");
  }
  // A complete dataset has nothing pending: leave no empty folder behind.
  std::error_code ec;
  fs::remove(c.layout.PendingDir(), ec);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress) progress(summary.progress);
  return summary;
}

}  // namespace agpush::pipeline
