#include "planner/hardware.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/check.h"

namespace throwcam {

double CameraBody::NoiseDn(double fallback_dn) const {
  if (!(saturation_e > 0)) return fallback_dn;
  return 255.0 * std::sqrt(0.5 * saturation_e + read_noise_e * read_noise_e) / saturation_e;
}

double CameraBody::SensorDiagonalM() const {
  return pixel_pitch_m * std::hypot(static_cast<double>(resolution_px[0]),
                                    static_cast<double>(resolution_px[1]));
}

const CameraBody* HardwareCatalogue::Body(const std::string& name) const {
  for (const CameraBody& b : bodies) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

const Lens* HardwareCatalogue::LensNamed(const std::string& name) const {
  for (const Lens& l : lenses) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

const HostInterface* HardwareCatalogue::Interface(const std::string& name) const {
  for (const HostInterface& i : interfaces) {
    if (i.name == name) return &i;
  }
  return nullptr;
}

bool HardwareCatalogue::Override(const PriceOverride& price, std::string* unknown) {
  for (CameraBody& b : bodies) {
    if (b.name == price.name) {
      b.price = price.price;
      return true;
    }
  }
  for (Lens& l : lenses) {
    if (l.name == price.name) {
      l.price = price.price;
      return true;
    }
  }
  for (HostInterface& i : interfaces) {
    if (i.name == price.name) {
      i.price = price.price;
      return true;
    }
  }
  if (unknown) *unknown = price.name;
  return false;
}

std::string Incompatibility(const CameraBody& body, const Lens& lens, double fps) {
  std::ostringstream why;
  // A C-mount lens sits 5 mm further from the sensor than a CS one: on a CS body it takes an
  // adapter ring; a CS lens on a C body cannot reach focus. S (M12) goes only on S.
  const bool fits = body.mount == lens.mount || (body.mount == "cs" && lens.mount == "c");
  if (!fits) {
    why << "a " << lens.mount << "-mount lens does not fit a " << body.mount << "-mount body";
    return why.str();
  }
  // A few per cent of dark corners are what makers allow themselves.
  constexpr double kCornerSlack = 1.05;
  if (body.SensorDiagonalM() > kCornerSlack * lens.image_circle_m) {
    why << "its image circle (" << 1e3 * lens.image_circle_m << " mm) does not cover the sensor ("
        << std::round(10e3 * body.SensorDiagonalM()) / 10 << " mm diagonal)";
    return why.str();
  }
  if (body.max_fps + 1e-9 < fps) {
    why << "the body runs at most " << body.max_fps << " fps at full resolution; the study takes "
        << fps;
    return why.str();
  }
  return {};
}

std::vector<HardwareOption> HardwareOptions(
    const HardwareCatalogue& catalogue, double fps, double fallback_noise_dn,
    std::vector<std::pair<std::string, std::string>>* refused) {
  std::vector<HardwareOption> out;
  for (size_t b = 0; b < catalogue.bodies.size(); ++b) {
    const CameraBody& body = catalogue.bodies[b];
    for (size_t l = 0; l < catalogue.lenses.size(); ++l) {
      const Lens& lens = catalogue.lenses[l];
      const std::string key = body.name + "+" + lens.name;
      const std::string why = Incompatibility(body, lens, fps);
      if (!why.empty()) {
        if (refused) refused->emplace_back(key, why);
        continue;
      }
      HardwareOption o;
      o.body = static_cast<int>(b);
      o.lens = static_cast<int>(l);
      o.key = key;
      o.price = body.price + lens.price + catalogue.per_camera_cost;
      o.sensor.resolution_px = body.resolution_px;
      o.sensor.pixel_pitch_m = body.pixel_pitch_m;
      o.sensor.focal_length_m = lens.focal_length_m;
      o.noise_dn = body.NoiseDn(fallback_noise_dn);
      o.sensor.noise_sigma_dn = o.noise_dn;
      o.bandwidth_gbit_s =
          8.0 * body.resolution_px[0] * body.resolution_px[1] * fps / 1e9;  // 8-bit mono
      o.horizontal_fov_deg = 2.0 * std::atan(0.5 * body.resolution_px[0] * body.pixel_pitch_m /
                                             lens.focal_length_m) * 180.0 / kPi;
      const HostInterface* host = catalogue.Interface(body.interface);
      THROWCAM_CHECK(host != nullptr, "body", body.name, "has no interface", body.interface);
      if (o.bandwidth_gbit_s > host->bandwidth_gbit_s) {
        std::ostringstream slow;
        slow << "at " << fps << " fps it sends " << o.bandwidth_gbit_s << " Gbit/s; one "
            << host->name << " host carries " << host->bandwidth_gbit_s;
        if (refused) refused->emplace_back(key, slow.str());
        continue;
      }
      out.push_back(o);
    }
  }
  return out;
}

std::optional<CameraToleranceOverride> OptionOverride(const HardwareCatalogue& catalogue,
                                                      const HardwareOption& option,
                                                      const RigOptions& rig,
                                                      const std::string& name) {
  if (rig.IsIdeal()) return std::nullopt;
  const CameraBody& body = catalogue.bodies[static_cast<size_t>(option.body)];
  const Lens& lens = catalogue.lenses[static_cast<size_t>(option.lens)];
  CameraToleranceOverride o;
  o.name = name;
  o.readout_s = body.shutter == Shutter::kRolling ? body.readout_s : 0.0;
  if (!body.trigger_input && rig.time.trigger == Trigger::kHardware) {
    o.trigger = Trigger::kFreeRunning;
  }
  const double scale = lens.distortion == Distortion::kLow      ? 0.5
                       : lens.distortion == Distortion::kMedium ? 1.0
                                                                : 2.0;
  std::vector<double> distortion = rig.intrinsics.distortion_sigma;
  if (!distortion.empty()) distortion[0] *= scale;
  o.distortion_sigma = distortion;
  return o;
}

std::vector<HostCount> HostsFor(const HardwareCatalogue& catalogue,
                                const std::vector<HardwareOption>& cameras) {
  std::vector<HostCount> out;
  for (const HostInterface& interface : catalogue.interfaces) {
    std::vector<double> loads;  // the cameras on this interface, largest first
    for (const HardwareOption& o : cameras) {
      if (catalogue.bodies[static_cast<size_t>(o.body)].interface == interface.name) {
        loads.push_back(o.bandwidth_gbit_s);
      }
    }
    if (loads.empty()) continue;
    std::sort(loads.begin(), loads.end(), std::greater<>());
    std::vector<std::pair<double, int>> hosts;  // bandwidth used, cameras
    for (double load : loads) {
      bool placed = false;
      for (auto& [used, count] : hosts) {
        if (count < interface.max_cameras && used + load <= interface.bandwidth_gbit_s + 1e-12) {
          used += load;
          ++count;
          placed = true;
          break;
        }
      }
      // A new host (HardwareOptions refuses a camera that alone needs more than one carries).
      if (!placed) hosts.emplace_back(load, 1);
    }
    HostCount h;
    h.interface = interface.name;
    h.hosts = static_cast<int>(hosts.size());
    h.price = h.hosts * interface.price;
    for (double load : loads) h.bandwidth_gbit_s += load;
    out.push_back(h);
  }
  return out;
}

double NetworkPrice(const HardwareCatalogue& catalogue, const std::vector<HardwareOption>& cameras) {
  double price = 0.0;
  for (const HardwareOption& o : cameras) price += o.price;
  for (const HostCount& h : HostsFor(catalogue, cameras)) price += h.price;
  return price;
}

}  // namespace throwcam
