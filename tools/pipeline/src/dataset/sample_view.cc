#include "agpush/pipeline/dataset/sample_view.h"

#include "agpush/base/files.h"
#include "agpush/base/numbers.h"
#include "agpush/pipeline/dataset/embedded_view.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

namespace agpush::pipeline {

namespace {

// The bytes of an IEEE number, least significant first whatever the host's
// order: what a browser's Float32Array and Float64Array read.
template <typename Float, typename Bits>
void AppendLittleEndian(std::string& out, Float value) {
  static_assert(sizeof(Float) == sizeof(Bits));
  Bits bits;
  std::memcpy(&bits, &value, sizeof bits);
  for (std::size_t i = 0; i < sizeof bits; ++i) out.push_back(static_cast<char>(bits >> (8 * i) & 0xff));
}

void AppendDouble(std::string& out, double v) { AppendLittleEndian<double, std::uint64_t>(out, v); }

std::string Base64(const std::string& bytes) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t word = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      word = word << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k) out.push_back(k <= n ? kDigits[word >> (18 - 6 * k) & 63] : '=');
  }
  return out;
}

// A JSON string that is also safe inside a <script> element: <, > and & as
// \u escapes, so that no "</script" can appear.
std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == '<' || c == '>' || c == '&') {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", c);
      out += escape;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string HtmlText(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string JsonNumbers(const std::vector<double>& values) {
  for (double v : values) {
    if (!std::isfinite(v)) return "null";
  }
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + base::FormatShortest(values[i]);
  return out + "]";
}

std::string Rgb(const std::vector<int>& c) {
  return "rgb(" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) + ")";
}

// The lowest and highest z of the cloud.
std::pair<double, double> HeightRange(const features::ObjectCloud& cloud) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : cloud.points->points) lo = std::min<double>(lo, p.z), hi = std::max<double>(hi, p.z);
  return {lo, hi};
}

std::string CloudJson(const SampleContent& c) {
  if (!c.cloud) return "\"cloud\": null, \"height_range\": null, \"sensor\": null";
  std::string bytes;
  for (const auto& p : c.cloud->points->points) {
    for (float v : {p.x, p.y, p.z}) AppendLittleEndian<float, std::uint32_t>(bytes, v);
  }
  const auto [lo, hi] = HeightRange(*c.cloud);
  const Eigen::Vector3d sensor = c.cloud->X_WC.translation();
  return "\"cloud\": \"" + Base64(bytes) + "\", \"height_range\": " + JsonNumbers({lo, hi}) +
         ", \"sensor\": " + JsonNumbers({sensor.x(), sensor.y(), sensor.z()});
}

std::string MotionJson(const SampleContent& c) {
  std::string poses, trajectory;
  for (const auto& p : c.poses) {
    for (double v : {p.t, p.p_WO.x(), p.p_WO.y(), p.p_WO.z(), p.q_WO.w(), p.q_WO.x(), p.q_WO.y(), p.q_WO.z()}) {
      AppendDouble(poses, v);
    }
  }
  for (const auto& s : c.trajectory) {
    for (double v : {s.t, s.p_WF.x(), s.p_WF.y(), s.p_WF.z()}) AppendDouble(trajectory, v);
  }
  return "\"poses\": \"" + Base64(poses) + "\", \"trajectory\": \"" + Base64(trajectory) + "\"";
}

std::string SampleJson(const SampleContent& c) {
  const SampleRow& r = c.row;
  return "{\"id\": " + std::to_string(r.index) + ", \"title\": " + JsonString(SampleTitle(r)) +
         ", \"subtitle\": " + JsonString(SampleSubtitle(c)) + ", \"caption\": " + JsonString(SheetCaption(r)) + ", " +
         CloudJson(c) + ", " + MotionJson(c) +
         ", \"contact\": " + JsonNumbers({r.contact_true_x, r.contact_true_y, r.contact_true_z}) +
         ", \"push\": " + JsonNumbers({r.push_dx, r.push_dy}) + "}";
}

// HeightRgb at 0 and 1: it is linear in between (plots.h's heatmap ramp).
std::string RampJson() {
  std::string out;
  for (double f : {0.0, 1.0}) {
    const std::vector<int> c = HeightRgb(f);
    out += (out.empty() ? "[" : ", ") + JsonNumbers({double(c[0]), double(c[1]), double(c[2])});
  }
  return out + "]";
}

// The PNG's colours, which the legend shows.
std::string ColoursJson() {
  auto rgb = [](const std::vector<int>& c) { return JsonNumbers({double(c[0]), double(c[1]), double(c[2])}); };
  return "{\"moved\": " + rgb(FinalPoseRgb()) + ", \"trajectory\": " + rgb(TrajectoryRgb()) +
         ", \"push\": " + rgb(PushArrowRgb()) + ", \"contact\": " + rgb(ContactRgb()) + "}";
}

std::string DataJson(const std::string& kind, const std::string& title, const std::vector<SampleContent>& samples,
                     const std::string& rows) {
  std::string out = "{\"kind\": " + JsonString(kind) + ", \"title\": " + JsonString(title) +
                    ", \"ramp\": " + RampJson() + ", \"colours\": " + ColoursJson() + ",\n\"samples\": [";
  for (std::size_t i = 0; i < samples.size(); ++i) out += (i ? ",\n" : "\n") + SampleJson(samples[i]);
  return out + "]" + (rows.empty() ? "" : ",\n\"rows\": " + rows) + "}";
}

// The colour scale (with heights when one cloud has them) and the other colours.
std::string LegendHtml(const std::string& low, const std::string& high) {
  const std::string gradient = "linear-gradient(to top, " + Rgb(HeightRgb(0)) + ", " + Rgb(HeightRgb(1)) + ")";
  auto entry = [](const std::vector<int>& rgb, const std::string& what) {
    return "<li><span class=\"swatch\" style=\"background: " + Rgb(rgb) + "\"></span>" + what + "</li>\n";
  };
  return "<aside class=\"legend\">\n<div>The cloud as seen, by height above the table:</div>\n"
         "<div class=\"scale\"><div class=\"ramp\" style=\"background: " + gradient +
         "\"></div><div class=\"scale-labels\"><span id=\"height-high\">" + high + "</span><span id=\"height-low\">" +
         low + "</span></div></div>\n<ul>\n" +
         entry(FinalPoseRgb(), "the cloud moved by the object's pose at t, and the object's path") +
         entry(TrajectoryRgb(), "the fingertip's path, and the fingertip at t") +
         entry(PushArrowRgb(), "the push (8 cm, ending at the contact)") + entry(ContactRgb(), "the contact") +
         "</ul>\n<div class=\"help\">Grid: 5 cm on the table (z = 0).</div>\n</aside>\n";
}

std::string HeightText(double z) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", z);
  return text;
}

std::string TimeHtml() {
  return "<div class=\"time\"><button id=\"play\" type=\"button\" title=\"play to the end\">&#9654;</button>"
         "<input id=\"time\" type=\"range\" min=\"0\" max=\"0\" step=\"0.001\" value=\"0\" aria-label=\"time [s]\">"
         "<output id=\"time-text\"></output></div>\n";
}

std::string Page(const std::string& title, const std::string& body, const std::string& data) {
  return std::string("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>") +
         HtmlText(title) + "</title>\n<style>\n" + ViewStyleText() + "</style>\n</head>\n<body>\n" + body +
         "<p id=\"message\"></p>\n"
         "<details class=\"help\"><summary>three.js r170 draws this page; its licence</summary><pre>" +
         HtmlText(ThreeLicenceText()) + "</pre></details>\n"
         "<script type=\"application/json\" id=\"agpush-data\">\n" + data +
         "\n</script>\n<script type=\"text/plain\" id=\"three-module\">\n" + ThreeModuleText() +
         "\n</script>\n<script type=\"text/plain\" id=\"three-orbit-controls\">\n" + ThreeOrbitControlsText() +
         "\n</script>\n<script type=\"module\">\n" + ViewScriptText() + "</script>\n</body>\n</html>\n";
}

std::string HelpHtml(const std::string& how) {
  return "<p class=\"help\">" + how + " The time is in the address: #t=seconds.</p>\n";
}

}  // namespace

std::string SampleViewHtml(const SampleContent& c) {
  const std::string title = SampleTitle(c.row), subtitle = SampleSubtitle(c);
  std::string body = "<header>\n<h1 id=\"title\">" + HtmlText(title) + "</h1>\n";
  if (!subtitle.empty()) {
    body += std::string("<p id=\"subtitle\"") + (c.row.valid() ? "" : " class=\"invalid\"") + ">" +
            HtmlText(subtitle) + "</p>\n";
  }
  std::string low = "lowest point", high = "highest point";
  if (c.cloud) {
    const auto [lo, hi] = HeightRange(*c.cloud);
    low = HeightText(lo), high = HeightText(hi);
  }
  body += "</header>\n<div class=\"sample\">\n<div id=\"view\" class=\"view\"></div>\n" + LegendHtml(low, high) +
          "</div>\n" + TimeHtml() +
          HelpHtml("Drag to turn, wheel to zoom, right-drag to pan.");
  return Page("agpush show: " + title, body, DataJson("sample", title, {c}, ""));
}

std::string LabelSheetViewHtml(const Dataset& d, const DatasetMeta& meta, const SheetOptions& o) {
  o.Validate();
  const auto contents = ReadSheetContent(d, meta, o.per_label);
  const std::string title =
      d.layout.root.filename().string() + ": the first " + std::to_string(o.per_label) + " valid samples of each label";
  std::string body = "<canvas id=\"sheet-canvas\"></canvas>\n<header>\n<h1 id=\"title\">" + HtmlText(title) +
                     "</h1>\n</header>\n" + TimeHtml() +
                     HelpHtml("Drag a cell to turn it.") +
                     "<div class=\"sheet\" style=\"--cell: " + std::to_string(o.panel_size) + "px\">\n";
  if (contents.empty()) body += "<p class=\"invalid\">no valid samples</p>\n";
  std::vector<SampleContent> samples;
  std::string rows = "[";
  for (std::size_t i = 0; i < contents.size(); ++i) {
    const std::string label = sim::ToString(d.classes[i]);
    body += "<div class=\"sheet-row\"><div class=\"sheet-label\">" + HtmlText(label) + "</div>\n";
    rows += std::string(i ? ",\n" : "") + "{\"label\": " + JsonString(label) + ", \"samples\": [";
    for (std::size_t j = 0; j < contents[i].size(); ++j) {
      const std::string k = std::to_string(samples.size());
      body += "<div class=\"cell\"><div class=\"cell-view\" data-sample=\"" + k + "\" title=\"" +
              HtmlText(SampleTitle(contents[i][j].row)) + "\"></div><div class=\"caption\">" +
              HtmlText(SheetCaption(contents[i][j].row)) + "</div></div>\n";
      rows += (j ? ", " : "") + k;
      samples.push_back(contents[i][j]);
    }
    body += "</div>\n";
    rows += "]}";
  }
  body += "</div>\n" + LegendHtml("lowest point of each cloud", "highest point");
  return Page("agpush show: " + title, body, DataJson("sheet", title, samples, rows + "]"));
}

void WriteViewHtml(const std::string& path, const std::string& html) {
  if (path.size() < 6 || path.compare(path.size() - 5, 5, ".html") != 0) {
    throw std::invalid_argument(path + ": a 3-D view's path must end in .html");
  }
  base::WriteFileAtomically(path, html);
}

}  // namespace agpush::pipeline
