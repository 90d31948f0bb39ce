// agpush.Dataset and the per-sample writers generate uses.
#include "arrays.h"
#include "bindings.h"

#include "agpush/base/files.h"
#include "agpush/base/png.h"
#include "agpush/features/object_cloud.h"
#include "agpush/pipeline/dataset/layout.h"
#include "agpush/pipeline/dataset/poses_csv.h"
#include "agpush/pipeline/dataset/reader.h"
#include "agpush/pipeline/evaluation/describe_sample.h"
#include "agpush/pipeline/evaluation/feature_table.h"
#include "agpush/sim/depth_image.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>

namespace agpush::python {
namespace {

using namespace pybind11::literals;

class PyDataset {
 public:
  explicit PyDataset(const std::string& path) : dataset_(pipeline::ReadDataset(path)) {
    for (std::size_t i = 0; i < dataset_.rows.size(); ++i) position_[dataset_.rows[i].index] = i;
  }

  std::string path() const { return dataset_.layout.root.string(); }
  std::size_t size() const { return dataset_.rows.size(); }

  py::array_t<std::int64_t> Ids(bool valid_only) const {
    std::vector<std::int64_t> ids;
    for (const auto& r : dataset_.rows)
      if (!valid_only || r.valid()) ids.push_back(r.index);
    return py::array_t<std::int64_t>(static_cast<py::ssize_t>(ids.size()), ids.data());
  }

  py::dict Samples() const;

  py::tuple Cloud(const py::object& id) const {
    const auto cloud = dataset_.source->Cloud(Row(id).index);
    return py::make_tuple(PointsArray(*cloud.points), ViewpointArray(*cloud.points));
  }
  py::array_t<double> Trajectory(const py::object& id) const {
    return TrajectoryArray(dataset_.source->Trajectory(Row(id).index));
  }
  py::array_t<double> Poses(const py::object& id) const {
    return PosesArray(dataset_.source->Poses(Row(id).index));
  }
  py::array_t<std::uint16_t> Depth(const py::object& id) const {
    const std::int64_t index = Row(id).index;
    const std::string file = dataset_.source->Where(index, pipeline::SampleFile::kDepth);
    const base::PngImage png = base::DecodePng(dataset_.source->Read(index, pipeline::SampleFile::kDepth), file);
    if (png.bit_depth != 16 || png.channels != 1) {
      throw std::invalid_argument(file + ": a depth PNG must be 16-bit single-channel (millimetres)");
    }
    py::array_t<std::uint16_t> a({static_cast<py::ssize_t>(png.height), static_cast<py::ssize_t>(png.width)});
    std::copy(png.samples.begin(), png.samples.end(), a.mutable_data());
    return a;
  }
  std::vector<std::string> Classes() const { return dataset_.ClassNames(); }

  // generate --features: (X float32 (n, dims), y labels, ids int64) of the
  // valid samples that could be described, in id order.
  py::tuple Features(const std::string& name) const {
    const features::DescriptorSpec spec = features::ParseDescriptorName(name);
    if (!dataset_.meta ||
        std::find(dataset_.meta->features.begin(), dataset_.meta->features.end(), spec.name) == dataset_.meta->features.end()) {
      return ComputedFeatures(spec);
    }
    std::vector<std::int64_t> valid;
    for (std::size_t k : dataset_.valid) valid.push_back(dataset_.rows[k].index);
    pipeline::StoredFeatures stored;
    {
      py::gil_scoped_release release;
      stored = pipeline::ReadStoredFeatures(dataset_.layout, dataset_.meta->count,
                                            pipeline::FeatureStoresOf({spec}).front(), valid);
    }
    std::vector<std::size_t> keep;
    for (std::size_t k = 0; k < valid.size(); ++k) {
      if (!stored.failed.count(valid[k])) keep.push_back(k);
    }
    py::array_t<float> X({static_cast<py::ssize_t>(keep.size()), static_cast<py::ssize_t>(spec.dims)});
    py::array_t<std::int64_t> ids(static_cast<py::ssize_t>(keep.size()));
    py::list labels;
    for (std::size_t r = 0; r < keep.size(); ++r) {
      for (int c = 0; c < spec.dims; ++c) X.mutable_at(static_cast<py::ssize_t>(r), c) = stored.X(static_cast<Eigen::Index>(keep[r]), c);
      ids.mutable_at(static_cast<py::ssize_t>(r)) = valid[keep[r]];
      labels.append(sim::ToString(dataset_.rows[dataset_.valid[keep[r]]].label));
    }
    return py::make_tuple(X, py::module_::import("numpy").attr("array")(labels, "dtype"_a = "U"), ids);
  }

 private:
  // Not stored: described now, as agpush evaluate would (every core).
  py::tuple ComputedFeatures(const features::DescriptorSpec& spec) const {
    pipeline::FeatureTable table;
    {
      py::gil_scoped_release release;
      pipeline::FeatureTableOptions options;
      options.jobs = 0;
      table = pipeline::BuildFeatureTable(dataset_, {spec}, options);
    }
    const auto n = static_cast<py::ssize_t>(table.samples.size());
    py::array_t<float> X({n, static_cast<py::ssize_t>(spec.dims)});
    py::array_t<std::int64_t> ids(n);
    py::list labels;
    for (py::ssize_t r = 0; r < n; ++r) {
      for (int c = 0; c < spec.dims; ++c) X.mutable_at(r, c) = table.descriptors[0].X(r, c);
      const pipeline::SampleRow& row = dataset_.rows[table.samples[static_cast<std::size_t>(r)]];
      ids.mutable_at(r) = row.index;
      labels.append(sim::ToString(row.label));
    }
    return py::make_tuple(X, py::module_::import("numpy").attr("array")(labels, "dtype"_a = "U"), ids);
  }

  // A sample id: its index, or the 8-digit id of the file names.
  const pipeline::SampleRow& Row(const py::object& id) const {
    std::int64_t index = -1;
    if (py::isinstance<py::str>(id)) {
      const std::string text = id.cast<std::string>();
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 8) {
        throw std::invalid_argument(path() + ": '" + text + "' is not a sample id (8 digits, or an integer)");
      }
      index = std::stoll(text);
    } else {
      index = id.cast<std::int64_t>();
    }
    const auto it = position_.find(index);
    if (it == position_.end()) {
      throw std::invalid_argument(path() + "/samples.csv has no sample " + std::to_string(index));
    }
    return dataset_.rows[it->second];
  }

  pipeline::Dataset dataset_;
  std::map<std::int64_t, std::size_t> position_;
};

py::dict PyDataset::Samples() const {
  const auto& rows = dataset_.rows;
  const auto n = static_cast<py::ssize_t>(rows.size());
  py::dict out;
  auto numbers = [&](const char* name, const std::function<double(const pipeline::SampleRow&)>& f) {
    py::array_t<double> a(n);
    for (py::ssize_t i = 0; i < n; ++i) a.mutable_at(i) = f(rows[static_cast<std::size_t>(i)]);
    out[name] = a;
  };
  auto integers = [&](const char* name, const std::function<std::int64_t(const pipeline::SampleRow&)>& f) {
    py::array_t<std::int64_t> a(n);
    for (py::ssize_t i = 0; i < n; ++i) a.mutable_at(i) = f(rows[static_cast<std::size_t>(i)]);
    out[name] = a;
  };
  auto texts = [&](const char* name, const std::function<std::string(const pipeline::SampleRow&)>& f) {
    py::list l;
    for (const auto& r : rows) l.append(f(r));
    out[name] = py::module_::import("numpy").attr("array")(l, "dtype"_a = "U");
  };
  using R = pipeline::SampleRow;
  integers("id", [](const R& r) { return r.index; });
  texts("object", [](const R& r) { return r.object; });
  texts("pose", [](const R& r) { return r.pose; });
  texts("push_category", [](const R& r) {
    return r.push_category == sim::PushCategory::kNone ? std::string() : sim::ToString(r.push_category);
  });
  texts("label", [](const R& r) { return sim::ToString(r.label); });
  texts("status", [](const R& r) { return sim::ToString(r.status); });
  texts("reason", [](const R& r) { return r.valid() ? std::string() : sim::ToString(r.reason); });
  {
    py::array_t<std::uint64_t> seeds(n);
    for (py::ssize_t i = 0; i < n; ++i) seeds.mutable_at(i) = rows[static_cast<std::size_t>(i)].seed;
    out["seed"] = seeds;
  }
  const std::pair<const char*, double R::*> doubles[] = {
      {"start_x", &R::start_x}, {"start_y", &R::start_y}, {"start_yaw_deg", &R::start_yaw_deg},
      {"scale", &R::scale}, {"mass", &R::mass}, {"friction", &R::friction},
      {"contact_true_x", &R::contact_true_x}, {"contact_true_y", &R::contact_true_y},
      {"contact_true_z", &R::contact_true_z}, {"push_dx", &R::push_dx}, {"push_dy", &R::push_dy},
      {"push_dz", &R::push_dz}, {"disp_x", &R::disp_x}, {"disp_y", &R::disp_y}, {"disp_z", &R::disp_z},
      {"yaw_change_deg", &R::yaw_change_deg}, {"tilt_deg", &R::tilt_deg}, {"travel_m", &R::travel_m}};
  for (const auto& [name, field] : doubles) numbers(name, [field = field](const R& r) { return r.*field; });
  integers("points", [](const R& r) { return r.points; });
  integers("distractors", [](const R& r) { return r.distractors; });
  return out;
}

void WriteCloud(const std::string& path, const FloatArray& points, const DoubleArray& viewpoint) {
  const features::ObjectCloud cloud = CloudFromArrays(points, viewpoint);
  py::gil_scoped_release release;
  features::WriteCloudPcdAtomically(path, *cloud.points);
}

void WriteDepth(const std::string& path, const py::array_t<std::uint16_t, py::array::c_style>& mm, int level) {
  if (mm.ndim() != 2) throw std::invalid_argument(path + ": depth must be an (H, W) uint16 array of millimetres");
  sim::DepthPngOptions options;
  options.compression = level;
  py::gil_scoped_release release;
  sim::WriteDepthPngMillimetres(path, mm.data(), static_cast<int>(mm.shape(1)), static_cast<int>(mm.shape(0)), options);
}

// The per-sample readers' docstrings: one id, the same errors.
std::string WithIdDoc(const char* summary, const char* returns, const char* more_value_errors = "") {
  return std::string(summary) +
         "\n\n"
         "Parameters\n"
         "----------\n"
         "id : int or str\n"
         "    The sample's id, or its 8-digit file-name id (\"00000012\").\n\n"
         "Returns\n"
         "-------\n" +
         returns +
         "\n\n"
         "Raises\n"
         "------\n"
         "ValueError\n"
         "    An id that is not a sample of samples.csv" +
         more_value_errors +
         ".\n"
         "OSError\n"
         "    The sample's file is missing or unreadable.";
}

// The constructor and the whole-dataset reads (ids, samples.csv).
void BindDatasetTable(py::class_<PyDataset>& c) {
  c.def(py::init<const std::string&>(), py::arg("path"),
        "Reads a dataset's samples.csv and checks that every valid sample has its files.\n\n"
        "Parameters\n"
        "----------\n"
        "path : str\n"
        "    The dataset folder.\n\n"
        "Raises\n"
        "------\n"
        "OSError\n"
        "    No such folder, no samples.csv, or a valid sample's cloud or trajectory is missing.\n"
        "ValueError\n"
        "    A malformed samples.csv or dataset.yaml.")
      .def_property_readonly("path", &PyDataset::path, "str: the dataset folder.")
      .def_property_readonly("classes", &PyDataset::Classes,
                             "list of str: the labels its valid samples hold, in agpush's class order.")
      .def("__len__", &PyDataset::size, "The number of samples (rows of samples.csv), valid or not.")
      .def("ids", &PyDataset::Ids, py::arg("valid_only") = false,
           "The sample ids, in samples.csv order.\n\n"
           "Parameters\n"
           "----------\n"
           "valid_only : bool, default False\n"
           "    Only the valid samples' ids.\n\n"
           "Returns\n"
           "-------\n"
           "(n,) numpy.ndarray of int64")
      .def("samples", &PyDataset::Samples,
           "samples.csv, one numpy array per column, a row per sample.\n\n"
           "Returns\n"
           "-------\n"
           "dict of str to numpy.ndarray\n"
           "    id, points, distractors (int64); seed (uint64); object, pose, push_category, label,\n"
           "    status, reason (str, \"\" where empty); start_x, start_y, start_yaw_deg, scale, mass,\n"
           "    friction, contact_true_x/y/z, push_dx/dy/dz, disp_x/y/z, yaw_change_deg, tilt_deg,\n"
           "    travel_m (float64; metres and degrees as named).");
}

// One sample's files, by id.
void BindDatasetSampleFiles(py::class_<PyDataset>& c) {
  const std::string cloud_doc =
      WithIdDoc("The sample's segmented object cloud, as read_cloud gives it.",
                "points : (N, 3) numpy.ndarray of float32\n"
                "    The points in the table frame [m].\n"
                "viewpoint : (7,) numpy.ndarray of float64\n"
                "    The PCD VIEWPOINT x y z qw qx qy qz (the camera pose).");
  const std::string trajectory_doc =
      WithIdDoc("The sample's fingertip trajectory.",
                "(M, 4) numpy.ndarray of float64\n"
                "    t [s], x, y, z [m] in the table frame.");
  const std::string poses_doc =
      WithIdDoc("The sample's object poses.",
                "(M, 8) numpy.ndarray of float64\n"
                "    t [s], x, y, z [m] (the centre of mass in the table frame), qw, qx, qy, qz.");
  const std::string depth_doc =
      WithIdDoc("The sample's depth image.",
                "(H, W) numpy.ndarray of uint16\n"
                "    Depth in millimetres, 0 = no measurement.",
                ", or a PNG that is not 16-bit single-channel");
  c.def("cloud", &PyDataset::Cloud, py::arg("id"), cloud_doc.c_str())
      .def("trajectory", &PyDataset::Trajectory, py::arg("id"), trajectory_doc.c_str())
      .def("poses", &PyDataset::Poses, py::arg("id"), poses_doc.c_str())
      .def("depth", &PyDataset::Depth, py::arg("id"), depth_doc.c_str());
}

void BindDatasetFeatures(py::class_<PyDataset>& c) {
  c.def("features", &PyDataset::Features, py::arg("name"),
        "One descriptor's rows of the valid samples it describes, in id order.\n\n"
        "Read from the matrices generate --features stored, or computed (on every core) when the\n"
        "dataset stores none for it. Samples whose push cannot be described are left out.\n\n"
        "Parameters\n"
        "----------\n"
        "name : str\n"
        "    One descriptor name (see descriptor_names).\n\n"
        "Returns\n"
        "-------\n"
        "X : (n, dims) numpy.ndarray of float32\n"
        "    A row per sample.\n"
        "y : (n,) numpy.ndarray of str\n"
        "    Their labels.\n"
        "ids : (n,) numpy.ndarray of int64\n"
        "    Their sample ids.\n\n"
        "Raises\n"
        "------\n"
        "ValueError\n"
        "    An unknown descriptor name.\n"
        "OSError\n"
        "    A sample's or the stored features' file is missing, unreadable or inconsistent.");
}

// What generate writes per sample from the camera: the cloud and depth image.
void BindSensorWriters(py::module_& m) {
  m.def("write_cloud", &WriteCloud, py::arg("path"), py::arg("points"), py::arg("viewpoint"),
        "Writes a cloud as generate does: binary_compressed PCD with VIEWPOINT = viewpoint, atomically.\n\n"
        "Parameters\n"
        "----------\n"
        "path : str\n"
        "    The PCD file to write (its folder must exist).\n"
        "points : (N, 3) array\n"
        "    The points in the table frame [m] (stored as float32).\n"
        "viewpoint : sequence of 7 floats\n"
        "    The PCD VIEWPOINT x y z qw qx qy qz (the camera pose).\n\n"
        "Returns\n"
        "-------\n"
        "None\n\n"
        "Raises\n"
        "------\n"
        "ValueError\n"
        "    A wrong shape, a non-finite value or a bad viewpoint.\n"
        "OSError\n"
        "    The file cannot be written (an existing file is left untouched).");
  m.def("write_depth_png", &WriteDepth, py::arg("path"), py::arg("depth"), py::arg("level") = 1,
        "Writes a depth image as generate does: a 16-bit grey PNG, atomically.\n\n"
        "Parameters\n"
        "----------\n"
        "path : str\n"
        "    The PNG file to write.\n"
        "depth : (H, W) array of uint16\n"
        "    Depth in millimetres, 0 = no measurement.\n"
        "level : int, default 1\n"
        "    The PNG encoder's libdeflate compression level, 0..9.\n\n"
        "Returns\n"
        "-------\n"
        "None\n\n"
        "Raises\n"
        "------\n"
        "ValueError\n"
        "    depth is not 2-D, or level is outside 0..9.\n"
        "OSError\n"
        "    The file cannot be written.");
}

// What generate writes per sample from the simulation: fingertip and object motion.
void BindMotionWriters(py::module_& m) {
  m.def(
      "write_trajectory",
      [](const std::string& path, const DoubleArray& a) {
        base::WriteFileAtomically(path, features::FormatTrajectoryCsv(TrajectoryFromArray(a, "trajectory")));
      },
      py::arg("path"), py::arg("trajectory"),
      "Writes a fingertip trajectory as generate's t,x,y,z CSV, atomically.\n\n"
      "Parameters\n"
      "----------\n"
      "path : str\n"
      "    The CSV file to write.\n"
      "trajectory : (M, 4) array\n"
      "    t [s], x, y, z [m]; M >= 2, finite, times never going back.\n\n"
      "Returns\n"
      "-------\n"
      "None\n\n"
      "Raises\n"
      "------\n"
      "ValueError\n"
      "    A wrong shape or an invalid trajectory.\n"
      "OSError\n"
      "    The file cannot be written.");
  m.def(
      "write_poses",
      [](const std::string& path, const DoubleArray& a) {
        base::WriteFileAtomically(path, pipeline::FormatPosesCsv(PosesFromArray(a, "poses")));
      },
      py::arg("path"), py::arg("poses"),
      "Writes object poses as generate's poses CSV, atomically.\n\n"
      "Parameters\n"
      "----------\n"
      "path : str\n"
      "    The CSV file to write.\n"
      "poses : (M, 8) array\n"
      "    t [s], x, y, z [m], qw, qx, qy, qz.\n\n"
      "Returns\n"
      "-------\n"
      "None\n\n"
      "Raises\n"
      "------\n"
      "ValueError\n"
      "    A wrong shape.\n"
      "OSError\n"
      "    The file cannot be written.");
}

}  // namespace

void BindDataset(py::module_& m) {
  py::class_<PyDataset> dataset(m, "Dataset",
                                "An agpush dataset folder (from generate, merge or import-real), in either layout\n"
                                "(per-sample files or tar packs, read in place).");
  BindDatasetTable(dataset);
  BindDatasetSampleFiles(dataset);
  BindDatasetFeatures(dataset);
  BindSensorWriters(m);
  BindMotionWriters(m);
}

}  // namespace agpush::python
