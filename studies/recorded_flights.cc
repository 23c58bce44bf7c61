#include "studies/recorded_flights.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "studies/csv_table.h"
#include "studies/csv_writer.h"

namespace throwcam {

namespace {

namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{1} << 30;

std::string Frames(long long first, long long last) {
  return "frames " + std::to_string(first) + "-" + std::to_string(last);
}

void CheckSize(const fs::path& path) {
  std::error_code ec;
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (ec) throw InputError({path.string(), 0, 0}, "cannot read the recording: " + ec.message());
  if (bytes > kMaxFileBytes) {
    throw InputError({path.string(), 0, 0}, "a recording of " + std::to_string(bytes >> 20) +
                                                 " MiB is over the 1024 MiB throwcam reads");
  }
}

// --- Qualisys QTM JSON ---------------------------------------------------------------------

// yaml-cpp reads JSON (a subset of YAML's flow style): the libraries take no JSON library.
std::vector<RecordedTrack> ReadQtmJson(const fs::path& path) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    throw InputError({path.string(), e.mark.line + 1, e.mark.column + 1},
                     "not JSON: " + e.msg);
  }
  const std::string file = path.filename().string();
  auto field = [&](const YAML::Node& j, const char* key, const std::string& where) {
    if (!j.IsMap() || !j[key]) {
      throw InputError({path.string(), 0, 0},
                       "not a Qualisys QTM JSON export: no '" + std::string(key) + "' in " + where);
    }
    return j[key];
  };
  auto number = [&](const YAML::Node& n, double* out) {
    if (!n.IsScalar()) return false;
    const std::optional<double> v = ParseFiniteNumber(n.Scalar());
    if (v) *out = *v;
    return v.has_value();
  };
  auto integer = [&](const YAML::Node& n, long long* out) {
    if (!n.IsScalar()) return false;
    const std::optional<long long> v = ParseInteger(n.Scalar());
    if (v) *out = *v;
    return v.has_value();
  };
  double hz = 0.0;
  if (!number(field(field(doc, "Timebase", "the file"), "Frequency", "Timebase"), &hz) ||
      !(hz > 0) || !(hz <= 1e6)) {
    throw InputError({path.string(), 0, 0}, "Timebase.Frequency must be a rate in Hz, 0 to 1e6");
  }
  const YAML::Node markers = field(doc, "Markers", "the file");
  if (!markers.IsSequence()) throw InputError({path.string(), 0, 0}, "Markers must be a list");
  std::vector<RecordedTrack> out;
  for (size_t m = 0; m < markers.size(); ++m) {
    const std::string where = "Markers[" + std::to_string(m) + "]";
    const YAML::Node marker = markers[m];
    const YAML::Node name = field(marker, "Name", where);
    const YAML::Node parts = field(marker, "Parts", where);
    if (!parts.IsSequence()) throw InputError({path.string(), 0, 0}, where + ".Parts must be a list");
    for (size_t p = 0; p < parts.size(); ++p) {
      const std::string at = where + ".Parts[" + std::to_string(p) + "]";
      const YAML::Node range = field(parts[p], "Range", at);
      const YAML::Node values = field(parts[p], "Values", at);
      long long start = 0, end = 0;
      if (!integer(field(range, "Start", at + ".Range"), &start) ||
          !integer(field(range, "End", at + ".Range"), &end) || !values.IsSequence() ||
          end < start || static_cast<long long>(values.size()) != end - start + 1) {
        throw InputError({path.string(), 0, 0},
                         at + ": Range.Start..End must number its Values, one per frame");
      }
      RecordedTrack t;
      t.name = file + ": " + (name.IsScalar() ? name.Scalar() : where) + " " + Frames(start, end);
      for (size_t k = 0; k < values.size(); ++k) {
        const YAML::Node v = values[k];
        if (v.IsNull()) continue;  // not seen in this frame
        Vec3 mm;
        if (!v.IsSequence() || v.size() < 3 || !number(v[0], &mm[0]) || !number(v[1], &mm[1]) ||
            !number(v[2], &mm[2])) {
          throw InputError({path.string(), v.Mark().line + 1, v.Mark().column + 1},
                           at + ".Values[" + std::to_string(k) + "] must be [x, y, z(, residual)] in mm");
        }
        if (!(mm.array().abs() < 1e7).all()) {
          throw InputError({path.string(), v.Mark().line + 1, v.Mark().column + 1},
                           at + ".Values[" + std::to_string(k) + "]: a position over 10 km");
        }
        t.t_s.push_back(static_cast<double>(start + static_cast<long long>(k)) / hz);
        t.position_m.push_back(mm / 1000.0);
        t.sigma_m.push_back(0.0);
      }
      if (!t.t_s.empty()) out.push_back(std::move(t));
    }
  }
  return out;
}

// --- Qualisys QTM TSV ----------------------------------------------------------------------

std::vector<std::string> SplitTabs(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream s(line);
  while (std::getline(s, field, '\t')) out.push_back(field);
  if (!line.empty() && line.back() == '\t') out.emplace_back();
  return out;
}

std::string Trim(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  while (!s.empty() && s.front() == ' ') s.erase(s.begin());
  return s;
}

// Points of one frame joined to tracks by nearest prediction (within `gate_m`).
class Associator {
 public:
  Associator(std::string file, double max_gap_s) : file_(std::move(file)), max_gap_s_(max_gap_s) {}

  void Add(long long frame, double t, const std::vector<Vec3>& points) {
    for (Open& o : open_) o.taken = false;
    for (const Vec3& p : points) {
      Open* best = nullptr;
      double best_d = kGateM;
      for (Open& o : open_) {
        if (o.taken || t - o.track.t_s.back() > max_gap_s_) continue;
        const double dt = t - o.track.t_s.back();
        const double d = (o.track.position_m.back() + o.velocity * dt - p).norm();
        if (d < best_d) {
          best_d = d;
          best = &o;
        }
      }
      if (!best) {
        open_.emplace_back();
        best = &open_.back();
        best->first_frame = frame;
      }
      if (!best->track.t_s.empty()) {
        const double dt = t - best->track.t_s.back();
        if (dt > 0) best->velocity = (p - best->track.position_m.back()) / dt;
      }
      best->track.t_s.push_back(t);
      best->track.position_m.push_back(p);
      best->track.sigma_m.push_back(0.0);
      best->last_frame = frame;
      best->taken = true;
    }
    // Tracks not seen for longer than a gap are done.
    for (auto it = open_.begin(); it != open_.end();) {
      if (t - it->track.t_s.back() > max_gap_s_) {
        Close(*it);
        it = open_.erase(it);
      } else {
        ++it;
      }
    }
  }
  std::vector<RecordedTrack> Finish() {
    for (Open& o : open_) Close(o);
    open_.clear();
    std::sort(done_.begin(), done_.end(),
              [](const RecordedTrack& a, const RecordedTrack& b) { return a.t_s[0] < b.t_s[0]; });
    return std::move(done_);
  }

 private:
  static constexpr double kGateM = 0.15;
  struct Open {
    RecordedTrack track;
    Vec3 velocity = Vec3::Zero();
    long long first_frame = 0, last_frame = 0;
    bool taken = false;
  };
  void Close(Open& o) {
    if (o.track.t_s.size() < 2) return;
    o.track.name = file_ + ": track " + std::to_string(done_.size()) + " " +
                   Frames(o.first_frame, o.last_frame);
    done_.push_back(std::move(o.track));
  }
  std::string file_;
  double max_gap_s_;
  std::vector<Open> open_;
  std::vector<RecordedTrack> done_;
};

std::vector<RecordedTrack> ReadQtmTsv(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path.string(), 0, 0}, "cannot read the recording");
  const std::string file = path.filename().string();
  std::string line;
  int number = 0;
  double hz = 0.0;
  std::vector<std::string> columns;
  auto at = [&](int column) { return SourceLocation{path.string(), number, column}; };
  while (std::getline(in, line)) {
    ++number;
    if (line.size() > (1u << 20)) throw InputError(at(1), "a line over 1 MiB");
    const std::vector<std::string> f = SplitTabs(Trim(line));
    if (f.empty()) continue;
    if (f[0] == "FREQUENCY" && f.size() >= 2) {
      const std::optional<double> v = ParseFiniteNumber(Trim(f[1]));
      if (!v || !(*v > 0) || !(*v <= 1e6)) throw InputError(at(11), "FREQUENCY must be a rate in Hz");
      hz = *v;
    }
    if (f[0] == "Frame") {
      columns = f;
      while (!columns.empty() && Trim(columns.back()).empty()) columns.pop_back();
      break;
    }
    if (number > 1000) break;
  }
  if (columns.empty()) {
    throw InputError({path.string(), 0, 0},
                     "not a Qualisys QTM TSV export: no 'Frame' header row in its first 1000 lines");
  }
  if (hz <= 0) throw InputError({path.string(), 0, 0}, "no FREQUENCY line before the data");
  if (columns.size() < 5 || columns[1] != "Time" || (columns.size() - 2) % 3 != 0) {
    throw InputError(at(1), "the header row must be Frame, Time, then X Y Z per marker");
  }
  const size_t slots = (columns.size() - 2) / 3;
  std::vector<bool> unlabelled(slots);
  bool any_unlabelled = false;
  for (size_t s = 0; s < slots; ++s) {
    const std::string name = Trim(columns[2 + 3 * s]);
    unlabelled[s] = name == "X";  // an empty name before " X"
    any_unlabelled = any_unlabelled || unlabelled[s];
  }
  Associator tracks(file, 0.02);
  std::vector<Vec3> points;
  long long previous = std::numeric_limits<long long>::min();
  while (std::getline(in, line)) {
    ++number;
    if (line.size() > (1u << 20)) throw InputError(at(1), "a line over 1 MiB");
    const std::vector<std::string> f = SplitTabs(Trim(line));
    if (f.empty() || (f.size() == 1 && f[0].empty())) continue;
    if (f.size() < columns.size()) {
      throw InputError(at(1), "has " + std::to_string(f.size()) + " fields, the header " +
                                  std::to_string(columns.size()));
    }
    const std::optional<long long> frame = ParseInteger(f[0]);
    if (!frame || *frame <= previous) throw InputError(at(1), "frame numbers must increase");
    previous = *frame;
    const double t = static_cast<double>(*frame - 1) / hz;  // QTM's Time: (frame - 1) / rate
    points.clear();
    int column = static_cast<int>(f[0].size() + f[1].size()) + 3;
    for (size_t s = 0; s < slots; ++s) {
      Vec3 mm;
      for (int c = 0; c < 3; ++c) {
        const std::string& text = f[2 + 3 * s + static_cast<size_t>(c)];
        const std::optional<double> v = ParseFiniteNumber(text);
        if (!v || !(std::abs(*v) < 1e7)) {
          throw InputError(at(column), "'" + text + "' is not a coordinate in mm");
        }
        mm[c] = *v;
        column += static_cast<int>(text.size()) + 1;
      }
      if ((any_unlabelled && !unlabelled[s]) || mm.isZero(0.0)) continue;  // empty slot
      points.push_back(mm / 1000.0);
    }
    tracks.Add(*frame, t, points);
  }
  return tracks.Finish();
}

// --- generic CSV ---------------------------------------------------------------------------

std::vector<RecordedTrack> ReadFlightCsv(const fs::path& path) {
  CsvReader csv(path);
  const bool metres = csv.HasColumn("x_m");
  if (!metres && !csv.HasColumn("x_mm")) {
    throw InputError({path.string(), 1, 1},
                     "needs t_s and x_m,y_m,z_m (or x_mm,y_mm,z_mm) columns");
  }
  const double scale = metres ? 1.0 : 1e-3;
  const std::string unit = metres ? "_m" : "_mm";
  const size_t c_t = csv.Column("t_s");
  const size_t c_x[3] = {csv.Column("x" + unit), csv.Column("y" + unit), csv.Column("z" + unit)};
  const bool has_id = csv.HasColumn("flight"), has_sigma = csv.HasColumn("sigma_m");
  const size_t c_id = has_id ? csv.Column("flight") : 0;
  const size_t c_sigma = has_sigma ? csv.Column("sigma_m") : 0;
  const std::string file = path.filename().string();
  struct Open {
    RecordedTrack track;
    int first_line = 0, last_line = 0;
  };
  std::vector<std::pair<std::string, Open>> open;
  std::vector<RecordedTrack> out;
  auto close = [&](Open& o, const std::string& id) {
    if (o.track.t_s.size() >= 2) {
      o.track.name = file + ": " + (has_id ? "flight " + id + " " : "") + "lines " +
                     std::to_string(o.first_line) + "-" + std::to_string(o.last_line);
      out.push_back(std::move(o.track));
    }
    o = Open{};
  };
  while (csv.Next()) {
    const std::string id = has_id ? csv.Text(c_id) : "";
    auto it = std::find_if(open.begin(), open.end(), [&](const auto& e) { return e.first == id; });
    if (it == open.end()) {
      open.emplace_back(id, Open{});
      it = open.end() - 1;
    }
    Open& o = it->second;
    const bool empty = csv.Empty(c_x[0]) && csv.Empty(c_x[1]) && csv.Empty(c_x[2]);
    if (empty) {
      close(o, id);  // a gap ends the flight's track
      continue;
    }
    const double t = csv.Number(c_t);
    if (!o.track.t_s.empty() && !(t > o.track.t_s.back())) {
      throw InputError(csv.At(c_t), "time stamps must increase" +
                                        std::string(has_id ? " within a flight" : ""));
    }
    Vec3 p;
    for (int c = 0; c < 3; ++c) p[c] = csv.Number(c_x[c]) * scale;
    if (!(p.array().abs() <= 1e4).all()) {
      throw InputError(csv.At(c_x[0]), "a position over 10 km (the unit: x_m or x_mm?)");
    }
    if (o.track.t_s.empty()) o.first_line = csv.line();
    o.last_line = csv.line();
    o.track.t_s.push_back(t);
    o.track.position_m.push_back(p);
    o.track.sigma_m.push_back(has_sigma && !csv.Empty(c_sigma) ? csv.Number(c_sigma) : 0.0);
  }
  for (auto& [id, o] : open) close(o, id);
  return out;
}

}  // namespace

std::vector<RecordedTrack> ReadRecording(const fs::path& path) {
  CheckSize(path);
  const std::string ext = path.extension().string();
  std::vector<RecordedTrack> tracks;
  if (ext == ".json") {
    tracks = ReadQtmJson(path);
  } else if (ext == ".tsv") {
    tracks = ReadQtmTsv(path);
  } else if (ext == ".csv") {
    tracks = ReadFlightCsv(path);
  } else {
    throw InputError({path.string(), 0, 0},
                     "a recording is .json or .tsv (Qualisys QTM exports) or .csv (t_s, x_m, y_m, "
                     "z_m); this is '" + ext + "'");
  }
  for (RecordedTrack& t : tracks) {
    for (size_t i = 1; i < t.t_s.size(); ++i) {
      if (!(t.t_s[i] > t.t_s[i - 1])) {
        throw InputError({path.string(), 0, 0}, t.name + ": time stamps must increase");
      }
    }
  }
  return tracks;
}

std::vector<RecordedFlight> SplitFlights(const RecordedTrack& track,
                                         const FlightSplitOptions& options) {
  std::vector<RecordedFlight> out;
  const size_t n = track.t_s.size();
  size_t run_start = 0;
  for (size_t end = 1; end <= n; ++end) {
    if (end < n && track.t_s[end] - track.t_s[end - 1] <= options.max_gap_s) continue;
    // A run without gaps: [run_start, end).
    const size_t m = end - run_start;
    const double span = track.t_s[end - 1] - track.t_s[run_start];
    if (m >= 5 && span > 0) {
      const double dt = span / static_cast<double>(m - 1);
      const size_t h = std::max<size_t>(2, static_cast<size_t>(std::lround(options.window_s / dt)));
      std::vector<char> free(m, 0);
      for (size_t i = h; i + h < m; ++i) {
        const size_t a = run_start + i - h, b = run_start + i, c = run_start + i + h;
        const double ta = track.t_s[a], tb = track.t_s[b], tc = track.t_s[c];
        const Vec3 acc = 2.0 *
                         ((track.position_m[c] - track.position_m[b]) / (tc - tb) -
                          (track.position_m[b] - track.position_m[a]) / (tb - ta)) /
                         (tc - ta);
        free[i] = std::abs(acc.z() + options.gravity_m_s2) < options.tolerance_m_s2 &&
                  acc.head<2>().norm() < options.tolerance_m_s2;
      }
      long long last_end = -1;
      for (size_t i = 0; i < m;) {
        if (!free[i]) {
          ++i;
          continue;
        }
        size_t j = i;
        while (j < m && free[j]) ++j;
        // Half a window either side of the free centres.
        const size_t first = i >= h / 2 ? i - h / 2 : 0;
        const size_t last = std::min(m - 1, j - 1 + h / 2);
        const double duration = track.t_s[run_start + last] - track.t_s[run_start + first];
        if (duration >= options.min_duration_s) {
          RecordedFlight f;
          for (size_t k = first; k <= last; ++k) {
            f.t_s.push_back(track.t_s[run_start + k]);
            f.position_m.push_back(track.position_m[run_start + k]);
            f.sigma_m.push_back(track.sigma_m[run_start + k]);
          }
          f.after_impact =
              last_end >= 0 && track.t_s[run_start + first] -
                                       track.t_s[run_start + static_cast<size_t>(last_end)] <
                                   options.rebound_s;
          f.seen_from_start = first > h;
          char when[64];
          std::snprintf(when, sizeof when, " flight %.3f-%.3f s", f.t_s.front(), f.t_s.back());
          f.name = track.name + when;
          out.push_back(std::move(f));
          last_end = static_cast<long long>(last);
        }
        i = j;
      }
    }
    run_start = end;
  }
  return out;
}

FlightModelError ReadModelError(const std::filesystem::path& path) {
  CsvLimits limits;
  limits.max_rows = 100000;
  limits.max_line_bytes = 4096;
  const CsvTable csv = CsvTable::Read(path, limits);
  const std::string file = path.string();
  if (csv.rows() == 0) throw InputError({file, 1, 0}, "the model error field has no rows");
  const size_t at[3] = {csv.Column("x_m"), csv.Column("y_m"), csv.Column("z_m")};
  const size_t d[3] = {csv.Column("dx_mm"), csv.Column("dy_mm"), csv.Column("dz_mm")};
  constexpr double kMostMm = 100.0;
  FlightModelError e;
  for (size_t r = 0; r < csv.rows(); ++r) {
    Vec3 p, q;
    for (int c = 0; c < 3; ++c) {
      p[c] = csv.Number(r, at[c]);
      q[c] = csv.Number(r, d[c]);
      if (std::abs(q[c]) > kMostMm) {
        throw InputError(csv.At(r, d[c]), "a model error of " + std::to_string(q[c]) +
                                              " mm: over " + std::to_string(kMostMm) +
                                              " mm, this is no flight model's error field");
      }
    }
    e.at_m.push_back(p);
    e.residual_m.push_back(1e-3 * q);
  }
  return e;
}

std::string ModelErrorCsv(const FlightModelError& e) {
  CsvWriter rows("x_m,y_m,z_m,dx_mm,dy_mm,dz_mm");
  for (size_t i = 0; i < e.at_m.size(); ++i) {
    for (int c = 0; c < 3; ++c) rows.Fixed(e.at_m[i][c], 5);
    for (int c = 0; c < 3; ++c) rows.Fixed(1000.0 * e.residual_m[i][c], 4);
    rows.EndRow();
  }
  return rows.str();
}

}  // namespace throwcam
