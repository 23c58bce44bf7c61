#include "prediction/bilstm.h"

#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <numeric>

#include "core/random.h"

namespace throwcam {
namespace {

constexpr std::int64_t kFormatVersion = 1;
// Standard deviations below this (m) are taken as this: a coordinate that barely varies
// between throws (the paper's regime) must not be blown up into noise.
constexpr double kMinStdM = 1e-4;

struct NetImpl : torch::nn::Module {
  NetImpl(std::int64_t units, std::int64_t predicted)
      : predicted_frames(predicted),
        encoder(torch::nn::LSTMOptions(3, units).batch_first(true).bidirectional(true)),
        decoder(torch::nn::LSTMOptions(2 * units, units).batch_first(true).bidirectional(true)),
        dense(2 * units, 3) {
    register_module("encoder", encoder);
    register_module("decoder", decoder);
    register_module("dense", dense);
  }

  // x: [batch, observed, 3] -> [batch, predicted, 3], both standardised.
  torch::Tensor forward(const torch::Tensor& x) {
    const auto encoded = encoder->forward(x);
    const torch::Tensor& h = std::get<0>(std::get<1>(encoded));  // [2, batch, units]
    // The encoder's summary: the forward pass's last state and the backward pass's, which has
    // read the whole sequence backwards (Keras' Bidirectional without return_sequences).
    torch::Tensor summary = torch::relu(torch::cat({h[0], h[1]}, 1));
    torch::Tensor repeated = summary.unsqueeze(1).repeat({1, predicted_frames, 1});
    torch::Tensor decoded = torch::relu(std::get<0>(decoder->forward(repeated)));
    return dense->forward(decoded);  // applied to every time step
  }

  std::int64_t predicted_frames;
  torch::nn::LSTM encoder;
  torch::nn::LSTM decoder;
  torch::nn::Linear dense;
};
TORCH_MODULE(Net);

torch::Tensor Stack(const std::vector<const std::vector<Vec3>*>& tracks, std::int64_t frames) {
  torch::Tensor out = torch::empty({static_cast<std::int64_t>(tracks.size()), frames, 3},
                                   torch::kFloat64);
  auto a = out.accessor<double, 3>();
  for (size_t i = 0; i < tracks.size(); ++i) {
    THROWCAM_CHECK(static_cast<std::int64_t>(tracks[i]->size()) == frames, "track of",
                   tracks[i]->size(), "frames where the model takes", frames);
    for (std::int64_t f = 0; f < frames; ++f)
      for (std::int64_t c = 0; c < 3; ++c)
        a[static_cast<std::int64_t>(i)][f][c] = (*tracks[i])[static_cast<size_t>(f)][c];
  }
  return out;
}

}  // namespace

struct BiLstmPredictor::Impl {
  Impl(std::int64_t units_in, std::int64_t observed, std::int64_t predicted)
      : units(units_in), observed_frames(observed), predicted_frames(predicted),
        net(units_in, predicted) {}

  torch::Tensor Normalise(const torch::Tensor& x_m) const {
    return ((x_m - input_mean) / input_std).to(torch::kFloat32);
  }
  torch::Tensor Denormalise(const torch::Tensor& y) const {
    return y.to(torch::kFloat64) * output_std + output_mean;
  }
  torch::Tensor Inputs(const std::vector<const ObservedTrack*>& observed) const {
    std::vector<const std::vector<Vec3>*> tracks;
    for (const ObservedTrack* o : observed) tracks.push_back(&o->position_m);
    return Stack(tracks, observed_frames);
  }

  std::int64_t units, observed_frames, predicted_frames;
  Net net;
  // Per (frame, coordinate), in metres, float64: [frames, 3].
  torch::Tensor input_mean, input_std, output_mean, output_std;
};

BiLstmPredictor::BiLstmPredictor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BiLstmPredictor::~BiLstmPredictor() = default;
BiLstmPredictor::BiLstmPredictor(BiLstmPredictor&&) noexcept = default;
BiLstmPredictor& BiLstmPredictor::operator=(BiLstmPredictor&&) noexcept = default;

int BiLstmPredictor::observed_frames() const { return static_cast<int>(impl_->observed_frames); }
int BiLstmPredictor::predicted_frames() const { return static_cast<int>(impl_->predicted_frames); }
int BiLstmPredictor::units() const { return static_cast<int>(impl_->units); }
long BiLstmPredictor::parameters() const {
  long n = 0;
  for (const torch::Tensor& p : impl_->net->parameters()) n += static_cast<long>(p.numel());
  return n;
}

BiLstmPredictor BiLstmPredictor::Train(const PredictionDataset& data, const BiLstmOptions& options,
                                       std::uint64_t seed, TrainingResult* result,
                                       const std::function<void(const TrainingEpoch&)>& on_epoch,
                                       const TrainingCheckpoint& checkpointing) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<const PredictionSample*> train = data.Select(Split::kTrain);
  const std::vector<const PredictionSample*> validation = data.Select(Split::kValidation);
  THROWCAM_CHECK(train.size() >= 2 && !validation.empty(), "training throws", train.size(),
                 "validation throws", validation.size());
  torch::set_num_threads(options.threads);
  torch::manual_seed(seed);
  auto impl = std::make_unique<Impl>(options.units, data.observed_frames, data.predicted_frames);

  auto inputs_of = [&](const std::vector<const PredictionSample*>& s) {
    std::vector<const ObservedTrack*> o;
    for (const PredictionSample* p : s) o.push_back(&p->observed);
    return impl->Inputs(o);
  };
  auto outputs_of = [&](const std::vector<const PredictionSample*>& s) {
    std::vector<const std::vector<Vec3>*> t;
    for (const PredictionSample* p : s) t.push_back(&p->future_m);
    return Stack(t, data.predicted_frames);
  };
  const torch::Tensor x_train_m = inputs_of(train), y_train_m = outputs_of(train);
  const torch::Tensor x_val_m = inputs_of(validation), y_val_m = outputs_of(validation);
  impl->input_mean = x_train_m.mean(0);
  impl->input_std = x_train_m.std(0).clamp_min(kMinStdM);
  impl->output_mean = y_train_m.mean(0);
  impl->output_std = y_train_m.std(0).clamp_min(kMinStdM);
  const torch::Tensor x_train = impl->Normalise(x_train_m);
  const torch::Tensor y_train = ((y_train_m - impl->output_mean) / impl->output_std).to(torch::kFloat32);
  const torch::Tensor x_val = impl->Normalise(x_val_m);

  auto validation_rmse_mm = [&]() {
    torch::NoGradGuard no_grad;
    impl->net->eval();
    const torch::Tensor predicted_m = impl->Denormalise(impl->net->forward(x_val));
    impl->net->train();
    return 1000.0 * std::sqrt((predicted_m - y_val_m).pow(2).mean().item<double>());
  };
  auto elapsed = [&]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };

  torch::optim::Adam optimiser(impl->net->parameters(),
                               torch::optim::AdamOptions(options.learning_rate));
  TrainingResult r;
  std::vector<torch::Tensor> best;
  const auto n = static_cast<std::int64_t>(train.size());
  std::vector<std::int64_t> order(static_cast<size_t>(n));
  Rng rng(seed, 0x62696c73746dULL);  // "bilstm"
  int since_best = 0;
  int first_epoch = 1;

  const bool resuming = checkpointing.resume && !checkpointing.path.empty() &&
                        std::filesystem::is_regular_file(checkpointing.path);
  if (resuming) {
    torch::serialize::InputArchive a;
    try {
      a.load_from(checkpointing.path.string());
      torch::Tensor shape, state, history;
      a.read("throwcam.shape", shape);
      if (shape.numel() != 4 || shape[0].item<std::int64_t>() != data.observed_frames ||
          shape[1].item<std::int64_t>() != data.predicted_frames ||
          shape[2].item<std::int64_t>() != options.units ||
          shape[3].item<std::int64_t>() != n) {
        throw ModelFileError(checkpointing.path.string() +
                             ": this checkpoint is of another model or dataset; remove it, or "
                             "train without --resume");
      }
      impl->net->load(a);
      torch::serialize::InputArchive adam;
      a.read("throwcam.adam", adam);
      optimiser.load(adam);
      a.read("throwcam.state", state);  // last epoch, best epoch, epochs since the best
      a.read("throwcam.history", history);  // [epochs + 1, 4]
      const auto h = history.accessor<double, 2>();
      for (std::int64_t i = 0; i < history.size(0); ++i)
        r.history.push_back({static_cast<int>(h[i][0]), h[i][1], h[i][2], h[i][3]});
      first_epoch = static_cast<int>(state[0].item<std::int64_t>()) + 1;
      r.best_epoch = static_cast<int>(state[1].item<std::int64_t>());
      since_best = static_cast<int>(state[2].item<std::int64_t>());
      r.best_validation_rmse_mm = r.history[static_cast<size_t>(r.best_epoch)].validation_rmse_mm;
      const size_t count = impl->net->parameters().size();
      for (size_t i = 0; i < count; ++i) {
        torch::Tensor b;
        a.read("throwcam.best." + std::to_string(i), b);
        best.push_back(b);
      }
    } catch (const ModelFileError&) {
      throw;
    } catch (const std::exception& e) {
      std::string what = e.what();
      throw ModelFileError(checkpointing.path.string() + ": cannot resume from this checkpoint (" +
                           what.substr(0, what.find('\n')) + ")");
    }
    // The shuffles of the epochs done, drawn again: the stream continues where it stopped.
    for (int epoch = 1; epoch < first_epoch; ++epoch) rng.Shuffle(order);
  } else {
    r.history.push_back({0, 0.0, validation_rmse_mm(), elapsed()});
    r.best_validation_rmse_mm = r.history[0].validation_rmse_mm;
    if (on_epoch) on_epoch(r.history[0]);
    for (const torch::Tensor& p : impl->net->parameters()) best.push_back(p.detach().clone());
  }

  auto save_checkpoint = [&](int epoch) {
    torch::serialize::OutputArchive a;
    impl->net->save(a);
    torch::serialize::OutputArchive adam;
    optimiser.save(adam);
    a.write("throwcam.adam", adam);
    a.write("throwcam.shape", torch::tensor({static_cast<std::int64_t>(data.observed_frames),
                                             static_cast<std::int64_t>(data.predicted_frames),
                                             static_cast<std::int64_t>(options.units), n},
                                            torch::kInt64));
    a.write("throwcam.state",
            torch::tensor({static_cast<std::int64_t>(epoch), static_cast<std::int64_t>(r.best_epoch),
                           static_cast<std::int64_t>(since_best)},
                          torch::kInt64));
    torch::Tensor history = torch::empty({static_cast<std::int64_t>(r.history.size()), 4},
                                         torch::kFloat64);
    auto h = history.accessor<double, 2>();
    for (size_t i = 0; i < r.history.size(); ++i) {
      const auto row = static_cast<std::int64_t>(i);
      h[row][0] = r.history[i].epoch;
      h[row][1] = r.history[i].train_loss;
      h[row][2] = r.history[i].validation_rmse_mm;
      h[row][3] = r.history[i].wall_s;
    }
    a.write("throwcam.history", history);
    for (size_t i = 0; i < best.size(); ++i) a.write("throwcam.best." + std::to_string(i), best[i]);
    const std::string tmp = checkpointing.path.string() + ".tmp";
    a.save_to(tmp);
    std::filesystem::rename(tmp, checkpointing.path);  // whole or not at all
  };

  const bool already_stopped = resuming && since_best >= options.patience;
  for (int epoch = first_epoch; epoch <= options.max_epochs && !already_stopped; ++epoch) {
    std::iota(order.begin(), order.end(), 0);
    rng.Shuffle(order);
    const torch::Tensor index = torch::tensor(order, torch::kInt64);
    double loss_sum = 0.0;
    std::int64_t batches = 0;
    for (std::int64_t b = 0; b < n; b += options.batch_size) {
      const torch::Tensor rows = index.slice(0, b, std::min(n, b + options.batch_size));
      optimiser.zero_grad();
      const torch::Tensor loss =
          torch::mse_loss(impl->net->forward(x_train.index_select(0, rows)),
                          y_train.index_select(0, rows));
      loss.backward();
      optimiser.step();
      loss_sum += loss.item<double>();
      ++batches;
    }
    const TrainingEpoch e{epoch, loss_sum / static_cast<double>(batches), validation_rmse_mm(),
                          elapsed()};
    r.history.push_back(e);
    if (on_epoch) on_epoch(e);
    bool stop = false;
    if (e.validation_rmse_mm < r.best_validation_rmse_mm) {
      r.best_validation_rmse_mm = e.validation_rmse_mm;
      r.best_epoch = epoch;
      since_best = 0;
      size_t i = 0;
      for (const torch::Tensor& p : impl->net->parameters()) best[i++] = p.detach().clone();
    } else if (++since_best >= options.patience) {
      r.stopped_early = true;
      stop = true;
    }
    if (!checkpointing.path.empty() && (epoch % checkpointing.every == 0 || stop))
      save_checkpoint(epoch);
    if (stop) break;
  }
  if (already_stopped) r.stopped_early = true;
  {
    torch::NoGradGuard no_grad;
    size_t i = 0;
    for (torch::Tensor& p : impl->net->parameters()) p.copy_(best[i++]);
  }
  impl->net->eval();
  if (result) *result = r;
  return BiLstmPredictor(std::move(impl));
}

void BiLstmPredictor::Save(const std::filesystem::path& path) const {
  torch::serialize::OutputArchive archive;
  impl_->net->save(archive);
  archive.write("throwcam.format", torch::tensor({kFormatVersion}, torch::kInt64));
  archive.write("throwcam.shape",
                torch::tensor({impl_->observed_frames, impl_->predicted_frames, impl_->units},
                              torch::kInt64));
  archive.write("throwcam.input_mean", impl_->input_mean);
  archive.write("throwcam.input_std", impl_->input_std);
  archive.write("throwcam.output_mean", impl_->output_mean);
  archive.write("throwcam.output_std", impl_->output_std);
  archive.save_to(path.string());
}

BiLstmPredictor BiLstmPredictor::Load(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw ModelFileError(path.string() + ": no model file here (train one with `throwcam train`)");
  }
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path.string());
    torch::Tensor format, shape;
    if (!archive.try_read("throwcam.format", format) || format.numel() != 1 ||
        format.item<std::int64_t>() != kFormatVersion) {
      throw ModelFileError(path.string() + ": not a throwcam Bi-LSTM model (format " +
                           std::to_string(kFormatVersion) + ")");
    }
    archive.read("throwcam.shape", shape);
    if (shape.numel() != 3) throw ModelFileError(path.string() + ": bad model shape record");
    const auto s = shape.accessor<std::int64_t, 1>();
    if (s[0] < 1 || s[1] < 1 || s[2] < 1 || s[0] > 100000 || s[1] > 100000 || s[2] > 100000) {
      throw ModelFileError(path.string() + ": bad model shape record");
    }
    auto impl = std::make_unique<Impl>(s[2], s[0], s[1]);
    impl->net->load(archive);
    archive.read("throwcam.input_mean", impl->input_mean);
    archive.read("throwcam.input_std", impl->input_std);
    archive.read("throwcam.output_mean", impl->output_mean);
    archive.read("throwcam.output_std", impl->output_std);
    const std::vector<std::int64_t> in{s[0], 3}, out{s[1], 3};
    if (impl->input_mean.sizes() != in || impl->input_std.sizes() != in ||
        impl->output_mean.sizes() != out || impl->output_std.sizes() != out) {
      throw ModelFileError(path.string() + ": the standardisation does not fit the model");
    }
    impl->net->eval();
    return BiLstmPredictor(std::move(impl));
  } catch (const ModelFileError&) {
    throw;
  } catch (const std::exception& e) {
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    throw ModelFileError(path.string() + ": cannot read the model (" + what + ")");
  }
}

std::vector<std::vector<Vec3>> BiLstmPredictor::PredictMany(
    const std::vector<const ObservedTrack*>& observed) const {
  std::vector<std::vector<Vec3>> out;
  if (observed.empty()) return out;
  c10::InferenceMode guard;
  const torch::Tensor y = impl_->Denormalise(impl_->net->forward(impl_->Normalise(impl_->Inputs(observed))));
  const auto a = y.accessor<double, 3>();
  for (std::int64_t i = 0; i < y.size(0); ++i) {
    std::vector<Vec3> track;
    for (std::int64_t f = 0; f < y.size(1); ++f) track.emplace_back(a[i][f][0], a[i][f][1], a[i][f][2]);
    out.push_back(std::move(track));
  }
  return out;
}

PredictedTrack BiLstmPredictor::Predict(const ObservedTrack& observed,
                                        const std::vector<double>& future_t_s) const {
  THROWCAM_CHECK(observed.frames() == observed_frames(), "the model takes", observed_frames(),
                 "observed frames, got", observed.frames());
  THROWCAM_CHECK(static_cast<int>(future_t_s.size()) == predicted_frames(), "the model predicts",
                 predicted_frames(), "frames, asked for", future_t_s.size());
  PredictedTrack out;
  out.future_m = PredictMany({&observed}).front();
  return out;
}

}  // namespace throwcam
