#include "agpush/pipeline/model/model_file.h"

#include "agpush/base/files.h"
#include "agpush/base/hash.h"
#include "agpush/base/numbers.h"

#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>

namespace agpush::pipeline {
namespace {

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + items[i];
  return out;
}

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

// Reads "key: value" lines from `bytes` at *pos, in order; each must be the
// key expected.
class HeaderReader {
 public:
  HeaderReader(const std::string& bytes, std::string path) : bytes_(bytes), path_(std::move(path)) {}
  std::string Line() {
    const std::size_t end = bytes_.find('\n', pos_);
    if (end == std::string::npos) throw std::runtime_error(path_ + ": truncated model header");
    std::string line = bytes_.substr(pos_, end - pos_);
    pos_ = end + 1;
    return line;
  }
  std::string Value(const std::string& key) {
    const std::string line = Line();
    const std::string prefix = key + ": ";
    if (line.compare(0, prefix.size(), prefix) != 0 && line != key + ":") {
      throw std::runtime_error(path_ + ": model header: expected '" + key + ":', got '" + line.substr(0, 60) + "'");
    }
    return line.size() > prefix.size() ? line.substr(prefix.size()) : "";
  }
  template <typename Parse>
  auto Number(const std::string& key, Parse parse) {
    const std::string v = Value(key);
    try {
      return parse(v, key);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path_ + ": model header: " + e.what());
    }
  }
  std::size_t position() const { return pos_; }

 private:
  const std::string& bytes_;
  std::string path_;
  std::size_t pos_ = 0;
};

std::string ReadModelBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the model file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string magic = "agpush-model: ";
  if (bytes.compare(0, magic.size(), magic) != 0) {
    throw std::runtime_error(path + ": not an agpush model file (it does not start with 'agpush-model:'; a bare "
                             "forest from TrainedForest::Save is not a model)");
  }
  return bytes;
}

std::int64_t ReadHeaderVersion(HeaderReader& r, const std::string& path) {
  const std::int64_t version = r.Number("agpush-model", base::ParseInt64);
  if (version > kModelFileVersion) {
    throw std::runtime_error(path + ": model header version " + std::to_string(version) +
                             " is newer than this build reads (" + std::to_string(kModelFileVersion) + ")");
  }
  if (version < 1) throw std::runtime_error(path + ": corrupt model header version " + std::to_string(version));
  return version;
}

// The fields after the version, through the feature names; version 1 has no
// objects line. A feature count beyond the file's size is corrupt, caught
// before the loop tries to read that many lines.
ModelHeader ReadHeaderFields(HeaderReader& r, std::int64_t version, std::size_t file_size, const std::string& path) {
  ModelHeader h;
  h.agpush_version = r.Value("agpush_version");
  h.descriptor = r.Value("descriptor");
  h.descriptor_fingerprint = r.Value("descriptor_fingerprint");
  h.target = r.Value("target");
  h.classes = Split(r.Value("classes"));
  h.scenario_hash = r.Value("scenario_hash");
  h.seed = r.Number("seed", base::ParseUint64);
  h.samples = r.Number("samples", base::ParseInt64);
  if (version >= 2) h.objects = Split(r.Value("objects"));
  const std::int64_t n_features = r.Number("features", base::ParseInt64);
  if (n_features < 1 || static_cast<std::size_t>(n_features) > file_size) {
    throw std::runtime_error(path + ": corrupt model header: " + std::to_string(n_features) + " features");
  }
  for (std::int64_t i = 0; i < n_features; ++i) h.features.push_back(r.Line());
  return h;
}

// Version 3 on checksums the header; an older one only warns, since it can
// still be read and saved again.
void CheckHeaderChecksum(HeaderReader& r, const std::string& bytes, std::int64_t version, const std::string& path) {
  if (version >= 3) {
    const std::string covered = bytes.substr(0, r.position());
    const std::string stored = r.Value("header_checksum");
    if (stored != base::ContentHash(covered)) {
      throw std::runtime_error(path + ": corrupt model header: header_checksum is " + stored.substr(0, 20) +
                               ", its bytes give " + base::ContentHash(covered) +
                               " (the header was edited or damaged; retrain or restore the file)");
    }
  } else {
    std::cerr << "agpush: warning: " << path << ": model header version " << version
              << " has no checksum, so a damaged class name or class order would go unnoticed; save it again "
                 "(agpush.load_model(path).save(path)) or retrain to protect it\n";
  }
}

void CheckForestMatchesHeader(const learning::TrainedForest& forest, const ModelHeader& h, const std::string& path) {
  const auto n_features = static_cast<std::int64_t>(h.features.size());
  if (forest.n_features() != n_features) {
    throw std::runtime_error(path + ": corrupt: the header names " + std::to_string(n_features) +
                             " features, the forest has " + std::to_string(forest.n_features()));
  }
  const bool classification = h.classification();
  if (classification != (forest.task() == learning::ForestTask::kClassification) ||
      (classification && static_cast<int>(h.classes.size()) != forest.n_classes())) {
    throw std::runtime_error(path + ": corrupt: target '" + h.target + "' with " + std::to_string(h.classes.size()) +
                             " classes does not match its " + learning::ToString(forest.task()) + " forest");
  }
}

}  // namespace

std::string DescriptorFingerprint(const features::DescriptorOptions& options) {
  return "v" + std::to_string(features::kDescriptorVersion) + "-" +
         base::ContentHash(features::OptionsFingerprint(options));
}

void SaveModel(const std::string& path, const Model& model) {
  const ModelHeader& h = model.header;
  std::ostringstream out;
  out << "agpush-model: " << kModelFileVersion << "\nagpush_version: " << h.agpush_version
      << "\ndescriptor: " << h.descriptor << "\ndescriptor_fingerprint: " << h.descriptor_fingerprint
      << "\ntarget: " << h.target << "\nclasses: " << Join(h.classes) << "\nscenario_hash: " << h.scenario_hash
      << "\nseed: " << h.seed << "\nsamples: " << h.samples << "\nobjects: " << Join(h.objects) << "\nfeatures: " << h.features.size() << "\n";
  for (const std::string& f : h.features) out << f << "\n";
  const std::string forest = model.forest.ToBytes();
  out << "forest_bytes: " << forest.size() << "\n";
  const std::string header = out.str();
  base::WriteFileAtomically(path, header + "header_checksum: " + base::ContentHash(header) + "\n\n" + forest);
}

Model LoadModel(const std::string& path) {
  const std::string bytes = ReadModelBytes(path);
  HeaderReader r(bytes, path);
  const std::int64_t version = ReadHeaderVersion(r, path);
  ModelHeader h = ReadHeaderFields(r, version, bytes.size(), path);
  const std::int64_t forest_bytes = r.Number("forest_bytes", base::ParseInt64);
  CheckHeaderChecksum(r, bytes, version, path);
  if (!r.Line().empty()) throw std::runtime_error(path + ": corrupt model header: no empty line before the forest");
  if (forest_bytes < 0 || bytes.size() - r.position() != static_cast<std::size_t>(forest_bytes)) {
    throw std::runtime_error(path + ": truncated or corrupt: the header announces a forest of " +
                             std::to_string(forest_bytes) + " bytes, " + std::to_string(bytes.size() - r.position()) +
                             " follow");
  }
  learning::TrainedForest forest = learning::TrainedForest::FromBytes(bytes.substr(r.position()), path);
  CheckForestMatchesHeader(forest, h, path);
  return Model{std::move(h), std::move(forest)};
}

void CheckModelMatchesBuild(const ModelHeader& header, const std::string& path,
                            const features::DescriptorOptions& options) {
  const std::string mine = DescriptorFingerprint(options);
  if (header.descriptor_fingerprint != mine) {
    throw std::invalid_argument(path + ": its " + header.descriptor + " features were computed with descriptor "
                                "fingerprint " + header.descriptor_fingerprint + ", this build computes " + mine +
                                "; retrain the model with this build");
  }
}

}  // namespace agpush::pipeline
