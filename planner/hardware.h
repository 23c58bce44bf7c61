// The hardware catalogue a network is bought from: camera bodies, lenses, the hosts their
// interfaces need, and what each camera costs to mount and cable. A camera of the network is
// one body with one lens (an Option): its sensor (resolution, pixel pitch, focal length,
// sensor noise) and its share of the real-rig budget (shutter, trigger, the lens's
// distortion class). The file is read by studies/ (network.catalogue); docs/reference/
// catalogue.md lists the shipped entries and their sources.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/enum_names.h"
#include "core/params.h"
#include "imaging/rig.h"
#include "imaging/sensor.h"

namespace throwcam {

enum class Shutter { kGlobal, kRolling };
template <>
struct EnumNames<Shutter> {
  static constexpr std::array<std::pair<Shutter, std::string_view>, 2> kNames = {
      {{Shutter::kGlobal, "global"}, {Shutter::kRolling, "rolling"}}};
};
enum class Distortion { kLow, kMedium, kHigh };
template <>
struct EnumNames<Distortion> {
  static constexpr std::array<std::pair<Distortion, std::string_view>, 3> kNames = {
      {{Distortion::kLow, "low"}, {Distortion::kMedium, "medium"}, {Distortion::kHigh, "high"}}};
};

struct CameraBody {
  std::string name;   // the catalogue's key: ids-ui-1220re-m-gl
  std::string model;  // as the maker writes it
  std::string sensor_chip;
  std::array<int, 2> resolution_px = {752, 480};
  double pixel_pitch_m = 6.0e-6;
  double max_fps = 60.0;  // at the full resolution
  Shutter shutter = Shutter::kGlobal;
  double readout_s = 0.0;  // rolling: first row to last at its fastest
  bool trigger_input = true;
  std::string interface = "usb3";  // a key of the catalogue's interfaces
  std::string mount = "c";         // c, cs or s (M12)
  // EMVA 1288 figures: the sensor noise at half the full well (shot noise and read noise),
  // in 8-bit grey levels, is 255 sqrt(saturation / 2 + read^2) / saturation. 0: unknown (the
  // study's sensor.noise_sigma_dn).
  double saturation_e = 0.0;
  double read_noise_e = 0.0;
  double price = 0.0;
  std::string source;  // the datasheet the figures are from

  // Its sensor noise in 8-bit grey levels, or `fallback_dn` where the catalogue has none.
  double NoiseDn(double fallback_dn) const;
  double SensorDiagonalM() const;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec().Required(), "the catalogue's key for this body");
    a.Field("model", model, Spec().Required(), "maker and model");
    a.Field("sensor_chip", sensor_chip, Spec(), "the image sensor");
    a.Field("resolution_px", resolution_px, Spec().Required().InRange(1, 100000), "width, height");
    a.Field("pixel_pitch_m", pixel_pitch_m, Spec().Required().Positive().AtMost(1e-3), "pixel pitch");
    a.Field("max_fps", max_fps, Spec().Required().Positive().AtMost(100000),
            "frame rate at the full resolution");
    a.Field("shutter", shutter, Spec().Required(), "global or rolling");
    a.Field("readout_s", readout_s, Spec().NonNegative().AtMost(1.0),
            "a rolling shutter's readout, first row to last (global: 0)");
    a.Field("trigger_input", trigger_input, Spec().Required(),
            "whether it takes a hardware trigger (without one it runs on its own clock)");
    a.Field("interface", interface, Spec().Required(), "one of the catalogue's interfaces");
    a.Field("mount", mount, Spec().Required(), "lens mount: c, cs or s (M12)");
    a.Field("saturation_e", saturation_e, Spec().NonNegative(),
            "saturation capacity in electrons (EMVA 1288; 0: unknown)");
    a.Field("read_noise_e", read_noise_e, Spec().NonNegative(),
            "temporal dark noise in electrons (EMVA 1288)");
    a.Field("price", price, Spec().Required().NonNegative(), "list price, in the catalogue's currency");
    a.Field("source", source, Spec().Required(), "the datasheet these figures are from");
  }
};

struct Lens {
  std::string name;
  std::string model;
  double focal_length_m = 6.0e-3;
  std::string mount = "c";
  double image_circle_m = 11.0e-3;  // the sensor diagonal it covers without vignetting
  Distortion distortion = Distortion::kLow;
  double price = 0.0;
  std::string source;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec().Required(), "the catalogue's key for this lens");
    a.Field("model", model, Spec().Required(), "maker and model");
    a.Field("focal_length_m", focal_length_m, Spec().Required().Positive().AtMost(1.0), "focal length");
    a.Field("mount", mount, Spec().Required(), "c, cs or s (M12)");
    a.Field("image_circle_m", image_circle_m, Spec().Required().Positive().AtMost(0.1),
            "the largest sensor diagonal it covers (its format: 2/3\" is 11 mm, 1\" 16 mm)");
    a.Field("distortion", distortion, Spec().Required(),
            "low, medium or high: how much of its distortion a calibration leaves (the rig's "
            "k1 sigma times 0.5, 1 or 2)");
    a.Field("price", price, Spec().Required().NonNegative(), "list price");
    a.Field("source", source, Spec().Required(), "the datasheet these figures are from");
  }
};

// What cameras of one interface plug into: a host port or controller, its bandwidth and how
// many cameras it takes.
struct HostInterface {
  std::string name;  // usb2, usb3, gige, csi2
  std::string host;  // what is bought: "USB 3 controller (PCIe card port)"
  double bandwidth_gbit_s = 1.0;
  int max_cameras = 1;
  double price = 0.0;
  std::string source;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec().Required(), "the key bodies name as their interface");
    a.Field("host", host, Spec().Required(), "what one host port or controller is");
    a.Field("bandwidth_gbit_s", bandwidth_gbit_s, Spec().Required().Positive(),
            "what one host carries, of image data");
    a.Field("max_cameras", max_cameras, Spec().Required().InRange(1, 1000),
            "cameras one host takes at most");
    a.Field("price", price, Spec().Required().NonNegative(), "price of one host");
    a.Field("source", source, Spec(), "where the figures are from");
  }
};

struct PriceOverride {
  std::string name;  // a body's, lens's or interface's key
  double price = 0.0;
  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec().Required(), "a body, lens or interface of the catalogue");
    a.Field("price", price, Spec().Required().NonNegative(), "its price for this study");
  }
};

struct HardwareCatalogue {
  std::string currency = "EUR";
  std::string price_date;  // when the list prices were taken
  double per_camera_cost = 0.0;  // mount, bracket and cabling of one camera
  std::vector<CameraBody> bodies;
  std::vector<Lens> lenses;
  std::vector<HostInterface> interfaces;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("currency", currency, Spec(), "of every price");
    a.Field("price_date", price_date, Spec().Required(), "when the list prices were taken");
    a.Field("per_camera_cost", per_camera_cost, Spec().NonNegative(),
            "mount, bracket and cabling of one camera");
    a.Field("bodies", bodies, Spec().Required(), "camera bodies");
    a.Field("lenses", lenses, Spec().Required(), "lenses");
    a.Field("interfaces", interfaces, Spec().Required(), "the hosts the bodies' interfaces need");
  }

  const CameraBody* Body(const std::string& name) const;
  const Lens* LensNamed(const std::string& name) const;
  const HostInterface* Interface(const std::string& name) const;
  // The study's prices in place of the list's; false (and the name) for one it does not hold.
  bool Override(const PriceOverride& price, std::string* unknown);
};

// One body with one lens: a camera the network can buy.
struct HardwareOption {
  int body = 0;  // indices into the catalogue
  int lens = 0;
  std::string key;  // body+lens: the name its cameras carry
  double price = 0.0;  // body, lens and per_camera_cost
  SensorOptions sensor;
  double noise_dn = 2.0;
  double bandwidth_gbit_s = 0.0;  // at the study's frame rate, 8-bit mono
  double horizontal_fov_deg = 0.0;
};

// Why a body and a lens do not make a camera for a study (empty: they do): the lens does not
// fit the mount (a C lens on a CS body takes a 5 mm ring; a CS lens on a C body does not
// focus), does not cover the sensor, or the body is too slow for the study's frame rate.
std::string Incompatibility(const CameraBody& body, const Lens& lens, double fps);

// Every compatible body and lens at `fps`, in catalogue order (bodies, then lenses);
// `refused`, when given, gets each refused pair and why.
std::vector<HardwareOption> HardwareOptions(
    const HardwareCatalogue& catalogue, double fps, double fallback_noise_dn,
    std::vector<std::pair<std::string, std::string>>* refused = nullptr);

// What a camera of this option changes in the rig's tolerances, as the rig's override for the
// camera called `name`: its shutter's readout, its trigger (a body without a trigger input runs
// on its own clock where the rig is triggered), its lens's distortion class (the rig's k1 sigma
// times 0.5, 1 or 2). Nothing for an ideal rig.
std::optional<CameraToleranceOverride> OptionOverride(const HardwareCatalogue& catalogue,
                                                      const HardwareOption& option,
                                                      const RigOptions& rig, const std::string& name);

// The hosts a network needs: per interface, cameras packed first-fit by bandwidth.
struct HostCount {
  std::string interface;
  int hosts = 0;
  double price = 0.0;  // of all of them
  double bandwidth_gbit_s = 0.0;  // the cameras' on it
};
std::vector<HostCount> HostsFor(const HardwareCatalogue& catalogue,
                                const std::vector<HardwareOption>& cameras);
// Cameras, their mounts and cables, and their hosts.
double NetworkPrice(const HardwareCatalogue& catalogue, const std::vector<HardwareOption>& cameras);

}  // namespace throwcam
