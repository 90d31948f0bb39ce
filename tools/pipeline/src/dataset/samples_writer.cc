#include "agpush/pipeline/dataset/samples_writer.h"

#include "agpush/base/files.h"
#include "agpush/pipeline/dataset/feature_packs.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

std::int64_t IndexSequence::PositionOf(std::int64_t index) const {
  const std::int64_t b = index / block;
  if (index < 0 || b < first || (b - first) % stride != 0) return -1;
  const std::int64_t k = (b - first) / stride * block + index % block;
  return k < count ? k : -1;
}

namespace {

std::runtime_error WriteError(const fs::path& path, int err) {
  return std::runtime_error(path.string() + ": cannot write: " + std::strerror(err));
}

// samples.csv's text, created with its header when absent or empty. A torn
// last line is cut off: it is rebuilt from its pending row, or the sample is
// generated again.
std::string RepairedSamplesCsv(const fs::path& csv, bool dimensions) {
  std::string text;
  if (fs::exists(csv)) text = base::ReadTextFile(csv.string(), "samples");
  const auto last_newline = text.rfind('\n');
  const std::size_t keep = last_newline == std::string::npos ? 0 : last_newline + 1;
  if (keep < text.size() || text.empty()) {
    text.resize(keep);
    if (text.empty()) text = SamplesCsvHeader(dimensions) + "\n";
    base::WriteFileAtomically(csv.string(), text);
  }
  return text;
}

// How many rows the text holds, each of which must be the next id of the
// sequence: a resumed run appends to its own dataset only.
std::int64_t CountContinuingRows(const std::string& text, const fs::path& csv, bool dimensions,
                                 const IndexSequence& sequence) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  if (line != SamplesCsvHeader(dimensions)) throw std::runtime_error(csv.string() + ":1: not a samples.csv header");
  std::int64_t next = 0;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    const SampleRow row = ParseSampleRow(line, csv.string() + ":" + std::to_string(line_no));
    if (next >= sequence.count || row.index != sequence.at(next)) {
      throw std::runtime_error(csv.string() + ":" + std::to_string(line_no) + ": id " + SampleId(row.index) +
                               " does not continue this dataset's id sequence (expected " +
                               (next < sequence.count ? SampleId(sequence.at(next)) : std::string("no more rows")) +
                               "); is this the same scenario, seed and shard?");
    }
    ++next;
  }
  return next;
}

/// A row found in .pending/ that samples.csv does not hold yet.
struct PendingRow {
  std::int64_t position;
  std::string line;
};

// Pending rows: kept when they continue the sequence, dropped (with stale
// temporaries) when already in samples.csv or when packs are written, since
// a pack member cannot be rebuilt from a row.
std::vector<PendingRow> RecoverPendingRows(const fs::path& pending_dir, const IndexSequence& sequence,
                                           std::int64_t next, bool drop_all) {
  std::vector<PendingRow> kept;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(pending_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp.") != std::string::npos) {
      fs::remove(entry.path(), ec);
      continue;
    }
    const std::string body = base::ReadTextFile(entry.path().string(), "pending row");
    const std::string row_line = body.substr(0, body.find('\n'));
    const SampleRow row = ParseSampleRow(row_line, entry.path().string());
    const std::int64_t pos = sequence.PositionOf(row.index);
    if (pos < 0) {
      throw std::runtime_error(entry.path().string() + ": sample " + SampleId(row.index) + " is not in this dataset");
    }
    if (pos < next || drop_all) {
      fs::remove(entry.path(), ec);
    } else {
      kept.push_back({pos, row_line});
    }
  }
  return kept;
}

}  // namespace

PackAppender::PackAppender(const DatasetLayout& layout, const IndexSequence& sequence)
    : layout_(layout), sequence_(sequence) {}

void PackAppender::Append(std::int64_t position, const std::vector<PackMember>& members) {
  const std::int64_t pack = layout_.PackOf(sequence_.at(position));
  if (!writer_ || pack != pack_) {
    writer_.reset();
    writer_ = std::make_unique<PackWriter>(layout_.Pack(pack), pack == resume_pack_ ? resume_offset_ : 0);
    pack_ = pack;
  }
  for (const PackMember& m : members) writer_->Append(m);
  if (position + 1 == sequence_.count || layout_.PackOf(sequence_.at(position + 1)) != pack) {
    writer_->Finish();
    writer_.reset();
  }
}

SamplesWriter::SamplesWriter(const DatasetLayout& layout, const IndexSequence& sequence, bool dimensions,
                             PackAppender* packs, FeatureAppender* features)
    : layout_(layout),
      sequence_(sequence),
      dimensions_(dimensions),
      packs_(packs),
      features_(features),
      file_(nullptr, &std::fclose) {
  const fs::path csv = layout_.SamplesCsv();
  std::error_code ec;
  fs::create_directories(layout_.PendingDir(), ec);
  if (ec) throw std::runtime_error(layout_.PendingDir().string() + ": cannot create: " + ec.message());
  next_ = CountContinuingRows(RepairedSamplesCsv(csv, dimensions_), csv, dimensions_, sequence_);

  file_.reset(std::fopen(csv.c_str(), "ab"));
  if (!file_) throw WriteError(csv, errno);
  for (PendingRow& p : RecoverPendingRows(layout_.PendingDir(), sequence_, next_, packs_ != nullptr)) {
    buffer_[p.position] = Waiting{std::move(p.line), {}, {}, true};
  }
  std::lock_guard<std::mutex> lock(mutex_);
  AppendContiguousLocked();
}

SamplesWriter::~SamplesWriter() = default;

std::int64_t SamplesWriter::next_position() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return next_;
}

bool SamplesWriter::IsCommitted(std::int64_t position) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return position < next_ || buffer_.count(position) > 0;
}

std::size_t SamplesWriter::waiting() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return buffer_.size();
}

void SamplesWriter::Complete(const SampleRow& row, std::vector<PackMember> members,
                             std::vector<DescriptorResult> features) {
  const std::int64_t pos = sequence_.PositionOf(row.index);
  if (pos < 0) throw std::invalid_argument("sample " + SampleId(row.index) + " is not in this dataset's id sequence");
  const std::string line = FormatSampleRow(row, dimensions_);
  if (!packs_) base::WriteFileAtomically(layout_.Pending(row.index).string(), line + "\n");
  std::lock_guard<std::mutex> lock(mutex_);
  buffer_[pos] = Waiting{line, std::move(members), std::move(features), false};
  AppendContiguousLocked();
}

void SamplesWriter::AppendContiguousLocked() {
  const fs::path csv = layout_.SamplesCsv();
  while (!buffer_.empty() && buffer_.begin()->first == next_) {
    if (packs_) packs_->Append(next_, buffer_.begin()->second.members);
    if (features_ && !buffer_.begin()->second.recovered) features_->Append(next_, buffer_.begin()->second.features);
    const std::string line = buffer_.begin()->second.line + "\n";
    const long before = std::ftell(file_.get());
    errno = 0;
    if (std::fwrite(line.data(), 1, line.size(), file_.get()) != line.size() || std::fflush(file_.get()) != 0) {
      const int err = errno != 0 ? errno : EIO;
      // Leave no torn line behind: cut back to the last complete row.
      std::clearerr(file_.get());
      if (before > 0 && ::ftruncate(::fileno(file_.get()), before) == 0) std::fseek(file_.get(), before, SEEK_SET);
      throw WriteError(csv, err);
    }
    base::NoteFileWrite();
    std::error_code ec;
    fs::remove(layout_.Pending(sequence_.at(next_)), ec);
    buffer_.erase(buffer_.begin());
    ++next_;
  }
}

}  // namespace agpush::pipeline
