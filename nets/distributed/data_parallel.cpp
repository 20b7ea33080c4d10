#include "nets/distributed/data_parallel.h"

// ProcessGroupGloo.hpp is empty unless USE_C10D_GLOO is defined: TorchConfig's compile
// definitions carry it for a libtorch built with Gloo (Debian's libtorch_cpu exports the class;
// libgloo-dev ships the gloo headers it includes); the fallback keeps this file compiling when a
// build passes no definitions through.
#ifndef USE_C10D_GLOO
#define USE_C10D_GLOO
#endif
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#ifdef DTF_WITH_NCCL
#ifndef USE_C10D_NCCL
#define USE_C10D_NCCL
#endif
#include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
#endif

#include <chrono>
#include <cstdlib>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace dtf::nets {
namespace {

using Clock = std::chrono::steady_clock;

std::string seconds(double s) {
  std::ostringstream text;
  text << s << " s";
  return text.str();
}

std::optional<std::string> environment(const char* name) {
  const char* value = std::getenv(name);
  if (!value || !*value) return std::nullopt;
  return std::string(value);
}

int parseInteger(const std::string& text, const std::string& what) {
  try {
    size_t used = 0;
    const long value = std::stol(text, &used);
    if (used != text.size()) throw std::invalid_argument("trailing characters");
    if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
      throw std::out_of_range("out of range");
    return static_cast<int>(value);
  } catch (const std::exception&) {
    throw std::invalid_argument(what + " must be an integer, got \"" + text + "\"");
  }
}

std::chrono::milliseconds timeoutOf(const DistributedOptions& options) {
  return std::chrono::milliseconds(static_cast<int64_t>(options.timeoutSeconds * 1000));
}

bool isLoopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

}  // namespace

std::pair<std::string, int> parseDistributedUrl(const std::string& url, const std::string& what) {
  const std::string scheme = "tcp://";
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument(what + " \"" + url + "\" is not tcp://HOST:PORT: " + why);
  };
  if (url.rfind(scheme, 0) != 0) throw bad("it must start with tcp://");
  const std::string rest = url.substr(scheme.size());
  const size_t colon = rest.rfind(':');
  if (colon == std::string::npos) throw bad("no :PORT");
  std::string host = rest.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  if (host.empty()) throw bad("no HOST");
  int port = 0;
  try {
    port = parseInteger(rest.substr(colon + 1), "its port");
  } catch (const std::invalid_argument&) {
    throw bad("the port is not a number");
  }
  if (port < 1 || port > 65535) throw bad("the port must be in 1..65535");
  return {host, port};
}

DistributedOptions distributedFromEnvironment(DistributedOptions flags) {
  std::string worldFrom = "--world-size", rankFrom = "--rank", urlFrom = "--dist-url";
  if (flags.url.empty()) {
    const auto addr = environment("MASTER_ADDR"), port = environment("MASTER_PORT");
    if (addr && !port) throw std::invalid_argument("MASTER_ADDR is set (" + *addr + ") but MASTER_PORT is not");
    if (port && !addr) throw std::invalid_argument("MASTER_PORT is set (" + *port + ") but MASTER_ADDR is not");
    if (addr) {
      const bool ipv6 = addr->find(':') != std::string::npos;
      flags.url = "tcp://" + (ipv6 ? "[" + *addr + "]" : *addr) + ":" + *port;
      urlFrom = "MASTER_ADDR/MASTER_PORT";
    }
  }
  if (flags.worldSize == 1) {
    if (const auto value = environment("WORLD_SIZE")) flags.worldSize = parseInteger(*value, "WORLD_SIZE"), worldFrom = "WORLD_SIZE";
  }
  if (flags.rank == 0) {
    if (const auto value = environment("RANK")) flags.rank = parseInteger(*value, "RANK"), rankFrom = "RANK";
  }
  if (flags.localRank == 0) {
    if (const auto value = environment("LOCAL_RANK")) flags.localRank = parseInteger(*value, "LOCAL_RANK");
  }
  if (flags.worldSize < 1)
    throw std::invalid_argument(worldFrom + " must be at least 1, got " + std::to_string(flags.worldSize));
  if (flags.rank < 0 || flags.rank >= flags.worldSize)
    throw std::invalid_argument(rankFrom + " " + std::to_string(flags.rank) + " is outside 0.." +
                                std::to_string(flags.worldSize - 1) + " (" + worldFrom + " " +
                                std::to_string(flags.worldSize) + ")");
  if (flags.localRank < 0) throw std::invalid_argument("LOCAL_RANK must not be negative, got " + std::to_string(flags.localRank));
  if (!(flags.timeoutSeconds > 0)) throw std::invalid_argument("--dist-timeout must be positive, got " + seconds(flags.timeoutSeconds));
  if (!flags.url.empty()) parseDistributedUrl(flags.url, urlFrom);
  if (flags.worldSize > 1 && flags.url.empty())
    throw std::invalid_argument(worldFrom + " " + std::to_string(flags.worldSize) +
                                " needs --dist-url tcp://HOST:PORT (or MASTER_ADDR and MASTER_PORT)");
  return flags;
}

BatchShard shardOfBatch(int64_t globalBatch, int rank, int worldSize) {
  if (worldSize < 1 || rank < 0 || rank >= worldSize)
    throw std::invalid_argument("shardOfBatch: rank " + std::to_string(rank) + " of " + std::to_string(worldSize));
  if (globalBatch <= 0) return {};
  const int64_t base = globalBatch / worldSize, extra = globalBatch % worldSize;
  BatchShard shard;
  shard.begin = rank * base + std::min<int64_t>(rank, extra);
  shard.end = shard.begin + base + (rank < extra ? 1 : 0);
  return shard;
}

struct DataParallelGroup::Impl {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroup> group;
  bool tensorsOnDevice = false;  // NCCL: buckets stay on the GPU; Gloo: they go through the CPU

  std::string who(const DistributedOptions& o) const {
    return "rank " + std::to_string(o.rank) + " of " + std::to_string(o.worldSize);
  }
  // Waits for a collective; a peer that died or stopped answering ends it with c10d's error,
  // named here with the rank, the operation and the timeout.
  void wait(const c10::intrusive_ptr<c10d::Work>& work, const DistributedOptions& o, const char* what) const {
    try {
      work->wait();
    } catch (const std::exception& e) {
      throw std::runtime_error(who(o) + ": " + what + " failed (another rank stopped or did not answer within " +
                               seconds(o.timeoutSeconds) + ", --dist-timeout): " + e.what());
    }
  }
};

DataParallelGroup::DataParallelGroup(DistributedOptions options) : options_(std::move(options)) {}
DataParallelGroup::~DataParallelGroup() = default;

std::shared_ptr<DataParallelGroup> DataParallelGroup::connect(const DistributedOptions& options) {
  if (options.worldSize <= 1) return std::shared_ptr<DataParallelGroup>(new DataParallelGroup(options));
  const auto [host, port] = parseDistributedUrl(options.url);
  c10d::TCPStoreOptions storeOptions;
  storeOptions.port = static_cast<std::uint16_t>(port);
  storeOptions.isServer = options.rank == 0;
  storeOptions.numWorkers = static_cast<size_t>(options.worldSize);
  storeOptions.waitWorkers = true;
  storeOptions.timeout = timeoutOf(options);
  c10::intrusive_ptr<c10d::Store> store;
  try {
    store = c10::make_intrusive<c10d::TCPStore>(host, storeOptions);
  } catch (const std::exception& e) {
    throw std::runtime_error("rank " + std::to_string(options.rank) + " of " + std::to_string(options.worldSize) +
                             " could not join " + options.url + " within " + seconds(options.timeoutSeconds) +
                             (options.rank == 0 ? " (serving the store there)" : "") + ": " + e.what());
  }
  return connectWithStore(options, store);
}

std::shared_ptr<DataParallelGroup> DataParallelGroup::connectWithStore(const DistributedOptions& options,
                                                                       const c10::intrusive_ptr<c10d::Store>& store) {
  std::shared_ptr<DataParallelGroup> group(new DataParallelGroup(options));
  if (options.worldSize <= 1) return group;
  group->impl_ = std::make_unique<Impl>();
  group->impl_->store = store;
  store->setTimeout(timeoutOf(options));
  const std::string host = options.url.empty() ? "127.0.0.1" : parseDistributedUrl(options.url).first;
  try {
#ifdef DTF_WITH_NCCL
    if (options.device.is_cuda()) {
      auto ncclOptions = c10d::ProcessGroupNCCL::Options::create();
      ncclOptions->timeout = timeoutOf(options);
      group->impl_->group = c10::make_intrusive<c10d::ProcessGroupNCCL>(store, options.rank, options.worldSize, ncclOptions);
      group->impl_->tensorsOnDevice = true;
      return group;
    }
#endif
    auto glooOptions = c10d::ProcessGroupGloo::Options::create(timeoutOf(options));
    // The interface a multi-machine run talks over: GLOO_SOCKET_IFNAME as in PyTorch, else the
    // loopback one for a local run, else the one the host name resolves to.
    if (const char* name = std::getenv("GLOO_SOCKET_IFNAME"); name && *name)
      glooOptions->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(name));
    else if (isLoopback(host))
      glooOptions->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
    else
      glooOptions->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
    group->impl_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(store, options.rank, options.worldSize, glooOptions);
  } catch (const std::exception& e) {
    throw std::runtime_error(group->impl_->who(options) + " could not connect to the other ranks" +
                             (options.url.empty() ? "" : " of " + options.url) + " within " +
                             seconds(options.timeoutSeconds) + ": " + e.what());
  }
  return group;
}

void DataParallelGroup::averageGradients(const std::vector<torch::Tensor>& parameters) {
  if (!impl_) return;
  torch::NoGradGuard noGrad;
  const auto start = Clock::now();
  // The parameters that take part: those requiring a grad, in the same order on every rank. A
  // rank without a grad for one puts zeros in its place and 0 in the mask, so the buckets line up
  // on every rank; after the reduction a parameter no rank had a grad for keeps none (the
  // optimiser skips it as a single process would), the others get the mean over the ranks (the
  // ranks without one contributed nothing to the global loss).
  std::vector<torch::Tensor> taking;
  for (const auto& p : parameters)
    if (p.defined() && p.requires_grad()) taking.push_back(p);
  if (taking.empty()) return;
  const torch::Device commDevice = impl_->tensorsOnDevice ? taking.front().device() : torch::Device(torch::kCPU);

  struct Bucket {
    std::vector<size_t> members;
    torch::Tensor flat;
    c10::intrusive_ptr<c10d::Work> work;
  };
  std::vector<Bucket> buckets;
  int64_t bucketBytes = 0;
  for (size_t i = 0; i < taking.size(); ++i) {
    const int64_t bytes = taking[i].numel() * static_cast<int64_t>(taking[i].element_size());
    const bool sameType = !buckets.empty() && taking[buckets.back().members.front()].scalar_type() == taking[i].scalar_type();
    if (buckets.empty() || !sameType || (bucketBytes > 0 && bucketBytes + bytes > bucketBytes_)) {
      buckets.emplace_back();
      bucketBytes = 0;
    }
    buckets.back().members.push_back(i);
    bucketBytes += bytes;
  }
  std::vector<float> maskValues(taking.size());
  for (size_t i = 0; i < taking.size(); ++i) maskValues[i] = taking[i].grad().defined() ? 1.0f : 0.0f;
  torch::Tensor mask = torch::tensor(maskValues, torch::kFloat32).to(commDevice);

  c10d::AllreduceOptions sum;
  sum.reduceOp = c10d::ReduceOp::SUM;
  for (auto& bucket : buckets) {
    std::vector<torch::Tensor> parts;
    for (size_t i : bucket.members) {
      const torch::Tensor& grad = taking[i].grad();
      parts.push_back(grad.defined() ? grad.reshape({-1}) : torch::zeros({taking[i].numel()}, taking[i].options()));
    }
    bucket.flat = torch::cat(parts).to(commDevice);
    std::vector<torch::Tensor> io{bucket.flat};
    bucket.work = impl_->group->allreduce(io, sum);
    stats_.calls += 1;
    stats_.bytes += bucket.flat.numel() * static_cast<int64_t>(bucket.flat.element_size());
  }
  {
    std::vector<torch::Tensor> io{mask};
    auto work = impl_->group->allreduce(io, sum);
    stats_.calls += 1;
    stats_.bytes += mask.numel() * 4;
    impl_->wait(work, options_, "the all-reduce of the gradients");
  }
  const auto ranks = mask.to(torch::kCPU);
  const float* had = ranks.data_ptr<float>();
  const double scale = 1.0 / options_.worldSize;
  for (auto& bucket : buckets) {
    impl_->wait(bucket.work, options_, "the all-reduce of the gradients");
    torch::Tensor averaged = bucket.flat.mul_(scale);
    int64_t offset = 0;
    for (size_t i : bucket.members) {
      torch::Tensor& param = taking[i];
      const int64_t n = param.numel();
      if (had[i] > 0) {
        torch::Tensor value = averaged.narrow(0, offset, n).view(param.sizes()).to(param.device());
        if (param.grad().defined())
          param.mutable_grad().copy_(value);
        else
          param.mutable_grad() = value.clone();
      }
      offset += n;
    }
  }
  stats_.seconds += std::chrono::duration<double>(Clock::now() - start).count();
}

void DataParallelGroup::allReduceSum(std::vector<double>& values) {
  if (!impl_ || values.empty()) return;
  const auto start = Clock::now();
  torch::Tensor t = torch::tensor(values, torch::kFloat64);
  std::vector<torch::Tensor> io{t};
  c10d::AllreduceOptions sum;
  sum.reduceOp = c10d::ReduceOp::SUM;
  impl_->wait(impl_->group->allreduce(io, sum), options_, "the sum of the logged values");
  const double* out = t.data_ptr<double>();
  std::copy(out, out + values.size(), values.begin());
  stats_.calls += 1;
  stats_.bytes += static_cast<int64_t>(values.size() * sizeof(double));
  stats_.seconds += std::chrono::duration<double>(Clock::now() - start).count();
}

void DataParallelGroup::broadcastParameters(const std::vector<torch::Tensor>& tensors) {
  if (!impl_) return;
  torch::NoGradGuard noGrad;
  c10d::BroadcastOptions fromMain;
  fromMain.rootRank = 0;
  for (const auto& tensor : tensors) {
    if (!tensor.defined() || tensor.numel() == 0) continue;
    torch::Tensor io = impl_->tensorsOnDevice || tensor.is_cpu() ? tensor.detach() : tensor.detach().to(torch::kCPU);
    const bool copied = !io.is_contiguous() || io.data_ptr() != tensor.data_ptr();
    if (!io.is_contiguous()) io = io.contiguous();
    std::vector<torch::Tensor> list{io};
    impl_->wait(impl_->group->broadcast(list, fromMain), options_, "the broadcast of rank 0's parameters");
    if (copied) tensor.detach().copy_(io);
  }
}

void DataParallelGroup::barrier() {
  if (!impl_) return;
  impl_->wait(impl_->group->barrier(), options_, "the barrier");
}

}  // namespace dtf::nets
