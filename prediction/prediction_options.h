// The study's `prediction` section: the dataset of throws (first frames observed by the
// cameras, last frames actual, Section 4.2 of the paper) and the predictors trained or fitted
// on it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/enum_names.h"
#include "core/params.h"
#include "imaging/sensor_kind.h"

namespace throwcam {

// The paper's encoder-decoder Bi-LSTM (Sect. 3.2, Fig. 10) and how it is trained.
struct BiLstmOptions {
  int units = 50;               // per direction, encoder and decoder
  int max_epochs = 300;         // stop here at the latest
  int patience = 30;            // stop after this many epochs without a better validation RMSE
  int batch_size = 32;
  double learning_rate = 1e-3;  // Adam
  // LibTorch intra-op threads. One is fastest for this small model: a second only contends
  // with OpenBLAS's own (measured: 4 s against 15 s for 10 epochs).
  int threads = 1;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("units", units, Spec().InRange(1, 4096), "LSTM units per direction");
    a.Field("max_epochs", max_epochs, Spec().InRange(1, 100000), "most training epochs");
    a.Field("patience", patience, Spec().InRange(1, 100000),
            "early stopping: epochs without a better validation RMSE");
    a.Field("batch_size", batch_size, Spec().InRange(1, 65536), "throws per Adam step");
    a.Field("learning_rate", learning_rate, Spec().Positive().AtMost(1.0), "Adam step size");
    a.Field("threads", threads, Spec().InRange(1, 256), "LibTorch threads");
  }
};

// "fit": estimate the drag coefficient with the study's drag jitter as its prior; "fixed":
// use the study's object.drag_coefficient. With no drag jitter the drag is always fixed.
enum class DragMode { kFit, kFixed };
template <>
struct EnumNames<DragMode> {
  static constexpr std::array<std::pair<DragMode, std::string_view>, 2> kNames = {
      {{DragMode::kFit, "fit"}, {DragMode::kFixed, "fixed"}}};
};

// Fitting the launch state (and the drag) to the observed frames through the flight model.
struct PhysicsOptions {
  DragMode drag = DragMode::kFit;
  int max_iterations = 30;  // Levenberg-Marquardt

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("drag", drag, Spec(), "'fit' (drag coefficient estimated) or 'fixed'");
    a.Field("max_iterations", max_iterations, Spec().InRange(1, 10000),
            "Levenberg-Marquardt iterations at most");
  }
};

struct PredictionOptions {
  int observed_frames = 12;  // the paper: 200 ms at 60 fps
  int predicted_frames = 5;  // the paper: the last 83 ms
  int throws = 3000;         // training + validation throws (the paper's 3000)
  double validation_fraction = 0.1;
  std::vector<int> test_sets = {100, 200, 500, 1000};  // the paper's Fig. 24; nested, from
                                                       // throws the training never sees
  SensorKind sensor = SensorKind::kImage;  // how the observed frames are measured
  std::vector<std::string> cameras;  // the cameras that observe (empty: all of the study's)
  int knn_neighbours = 5;
  BiLstmOptions bilstm;
  PhysicsOptions physics;
  std::optional<std::string> model_error;  // identify's model_error.csv, relative to the study

  int TestThrows() const {
    int most = 0;
    for (int n : test_sets) most = n > most ? n : most;
    return most;
  }

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("observed_frames", observed_frames, Spec().InRange(3, 10000),
            "frames the cameras observe (the model's input)");
    a.Field("predicted_frames", predicted_frames, Spec().InRange(1, 10000),
            "frames after them to predict");
    a.Field("throws", throws, Spec().InRange(10, 10000000), "training + validation throws");
    a.Field("validation_fraction", validation_fraction, Spec().Positive().Below(1.0),
            "share of the throws held out for early stopping");
    a.Field("test_sets", test_sets, Spec().InRange(1, 10000000),
            "sizes of the nested test sets, drawn after the training throws");
    a.Field("sensor", sensor, Spec(), "'image' (render + detect) or 'analytic' (noise model)");
    a.Field("cameras", cameras, Spec(), "names of the observing cameras (empty: all)");
    a.Field("knn_neighbours", knn_neighbours, Spec().InRange(1, 10000),
            "k of the nearest-neighbour baseline");
    a.Field("bilstm", bilstm, Spec(), "the encoder-decoder Bi-LSTM");
    a.Field("physics", physics, Spec(), "the physics predictor");
    a.Field("model_error", model_error, Spec(),
            "the flight model's error field that `identify` learned from recorded flights "
            "(its model_error.csv, relative to the study): physics and ekf take it off");
  }
};

}  // namespace throwcam
