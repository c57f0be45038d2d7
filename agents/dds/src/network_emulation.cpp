#include "convoy/dds/network_emulation.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <queue>
#include <thread>
#include <vector>

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastdds/rtps/common/LocatorList.hpp>
#include <fastdds/rtps/common/LocatorSelector.hpp>

#include "convoy/dds/forwarding_listener.h"
#include "convoy/dds/participant.h"
#include "convoy/fleet/sanitize.h"
#include "convoy/network/impairment.h"
#include "convoy/network/link_clock.h"
#include "convoy/network/scenario_loader.h"

namespace convoy::dds {

namespace rtps = eprosima::fastrtps::rtps;
namespace frtps = eprosima::fastdds::rtps;
using Prefix = std::array<unsigned char, 12>;

namespace detail {

// What the listener learns and every transport of the participant reads, under one lock.
struct EmulationState {
  EmulationState(network::Scenario scenario, std::string host_name)
      : host(std::move(host_name)), impairment(std::move(scenario), host) {}

  const std::string host;
  std::mutex mutex;
  network::Impairment impairment;
  network::LinkClock clock;
  std::map<Prefix, std::string> hosts;  // GUID prefix -> announced host
  std::uint64_t unknown_sender = 0;
  std::uint64_t send_errors = 0;
};

}  // namespace detail

namespace {

double wall_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Prefix to_prefix(const rtps::GuidPrefix_t& p) {
  Prefix out{};
  std::memcpy(out.data(), p.value, out.size());
  return out;
}

// The sender's GUID prefix from an RTPS message header ("RTPS", version, vendor, prefix).
bool header_prefix(const rtps::octet* data, std::uint32_t size, Prefix& out) {
  if (size < 20 || std::memcmp(data, "RTPS", 4) != 0) return false;
  std::memcpy(out.data(), data + 8, out.size());
  return true;
}

// True for a participant announcement (SPDP): a DATA submessage from the builtin participant
// writer (entity id 00.01.00.c2).
bool is_participant_announcement(const rtps::octet* data, std::uint32_t size) {
  constexpr std::uint32_t kHeader = 20;
  constexpr rtps::octet kData = 0x15;
  constexpr rtps::octet kSpdpWriter[4] = {0x00, 0x01, 0x00, 0xc2};
  std::uint32_t at = kHeader;
  while (at + 4 <= size) {
    const rtps::octet id = data[at];
    const bool little = (data[at + 1] & 0x01) != 0;
    const std::uint32_t length =
        little ? (data[at + 2] | (data[at + 3] << 8)) : ((data[at + 2] << 8) | data[at + 3]);
    if (id == kData && at + 4 + 12 <= size) {
      return std::memcmp(data + at + 4 + 8, kSpdpWriter, 4) == 0;
    }
    if (length == 0) return false;  // the last submessage
    at += 4 + length;
  }
  return false;
}

// Copies the destinations of a send without consuming the caller's iterators (Fast DDS passes
// one of these two iterator types).
template <class It>
bool copy_locators(frtps::LocatorsIterator* begin, frtps::LocatorsIterator* end,
                   std::vector<rtps::Locator_t>& out) {
  auto* b = dynamic_cast<It*>(begin);
  auto* e = dynamic_cast<It*>(end);
  if (b == nullptr || e == nullptr) return false;
  It it(*b);
  const It last(*e);
  for (; it != last; ++it) out.push_back(*it);
  return true;
}

class ImpairedTransportDescriptor final : public frtps::ChainingTransportDescriptor {
 public:
  ImpairedTransportDescriptor(std::shared_ptr<frtps::TransportDescriptorInterface> low,
                              std::shared_ptr<detail::EmulationState> state)
      : ChainingTransportDescriptor(std::move(low)), state_(std::move(state)) {}
  frtps::TransportInterface* create_transport() const override;

 private:
  std::shared_ptr<detail::EmulationState> state_;
};

// The decorator: judges what it receives, shapes what it sends; deferred deliveries and sends
// run on a worker thread of its own, in wall-time order.
class ImpairedTransport final : public frtps::ChainingTransport {
 public:
  ImpairedTransport(const ImpairedTransportDescriptor& descriptor,
                    std::shared_ptr<detail::EmulationState> state);
  ~ImpairedTransport() override;

  frtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }

  bool send(rtps::SenderResource* low_sender_resource, const rtps::octet* send_buffer,
            std::uint32_t send_buffer_size, frtps::LocatorsIterator* destination_locators_begin,
            frtps::LocatorsIterator* destination_locators_end,
            const std::chrono::steady_clock::time_point& timeout) override;
  void receive(frtps::TransportReceiverInterface* next_receiver, const rtps::octet* receive_buffer,
               std::uint32_t receive_buffer_size, const rtps::Locator_t& local_locator,
               const rtps::Locator_t& remote_locator) override;
  bool CloseInputChannel(const rtps::Locator_t& locator) override;

 private:
  struct Pending {
    double wall_s = 0.0;
    std::uint64_t seq = 0;
    frtps::TransportReceiverInterface* next = nullptr;  // null: a send to `remote`
    rtps::Locator_t local;
    rtps::Locator_t remote;
    std::vector<rtps::octet> data;
    int copies = 1;
  };
  struct Later {
    bool operator()(const Pending& a, const Pending& b) const {
      return a.wall_s != b.wall_s ? a.wall_s > b.wall_s : a.seq > b.seq;
    }
  };

  void enqueue(Pending p);
  void run();
  void send_own(const rtps::Locator_t& to, const rtps::octet* data, std::size_t size);

  ImpairedTransportDescriptor descriptor_;
  std::shared_ptr<detail::EmulationState> state_;
  int socket_ = -1;
  std::mutex queue_mutex_;
  std::condition_variable wake_;
  std::priority_queue<Pending, std::vector<Pending>, Later> queue_;
  std::uint64_t seq_ = 0;
  std::size_t pending_sends_ = 0;
  bool stop_ = false;
  std::mutex deliver_mutex_;  // held while a deferred packet is handed on
  std::thread worker_;
};

frtps::TransportInterface* ImpairedTransportDescriptor::create_transport() const {
  return new ImpairedTransport(*this, state_);
}

ImpairedTransport::ImpairedTransport(const ImpairedTransportDescriptor& descriptor,
                                     std::shared_ptr<detail::EmulationState> state)
    : ChainingTransport(descriptor), descriptor_(descriptor), state_(std::move(state)) {
  socket_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (socket_ >= 0) {
    const unsigned char loop = 1;
    ::setsockopt(socket_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  }
  worker_ = std::thread([this] { run(); });
}

ImpairedTransport::~ImpairedTransport() {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  worker_.join();
  if (socket_ >= 0) ::close(socket_);
}

void ImpairedTransport::send_own(const rtps::Locator_t& to, const rtps::octet* data,
                                 std::size_t size) {
  bool ok = false;
  if (socket_ >= 0 && to.kind == LOCATOR_KIND_UDPv4) {
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(to.port));
    std::memcpy(&addr.sin_addr.s_addr, to.address + 12, 4);
    ok = ::sendto(socket_, data, size, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&addr),
                  sizeof addr) == static_cast<ssize_t>(size);
  }
  if (!ok) {
    std::lock_guard<std::mutex> lock(state_->mutex);
    ++state_->send_errors;
  }
}

bool ImpairedTransport::send(rtps::SenderResource* low_sender_resource,
                             const rtps::octet* send_buffer, std::uint32_t send_buffer_size,
                             frtps::LocatorsIterator* destination_locators_begin,
                             frtps::LocatorsIterator* destination_locators_end,
                             const std::chrono::steady_clock::time_point& timeout) {
  std::vector<rtps::Locator_t> dests;
  const bool copied =
      copy_locators<rtps::Locators>(destination_locators_begin, destination_locators_end, dests) ||
      copy_locators<rtps::LocatorSelector::iterator>(destination_locators_begin,
                                                     destination_locators_end, dests);
  if (!copied) {
    dests.clear();
    for (; *destination_locators_begin != *destination_locators_end;
         ++(*destination_locators_begin)) {
      dests.push_back(**destination_locators_begin);
    }
  }
  const double wall_s = wall_now_s();
  const bool broadcast =
      dests.size() > 1 && is_participant_announcement(send_buffer, send_buffer_size);
  std::vector<std::pair<double, const rtps::Locator_t*>> deferred;
  bool shaping = false;
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    const double sim_s = state_->clock.sim_s(wall_s);
    const double link_s = state_->clock.link_s(wall_s);
    {
      std::lock_guard<std::mutex> qlock(queue_mutex_);
      shaping = state_->impairment.shaping(sim_s) || pending_sends_ > 0;
    }
    std::optional<double> leave_s;
    for (std::size_t i = 0; i < dests.size(); ++i) {
      if (i == 0 || !broadcast) {
        leave_s = state_->impairment.on_send(sim_s, link_s, send_buffer_size);
      }
      if (shaping && leave_s) {
        deferred.emplace_back(wall_s + state_->clock.to_wall_s(*leave_s - link_s), &dests[i]);
      }
    }
  }
  if (!shaping) {
    if (copied) {
      return low_sender_resource->send(send_buffer, send_buffer_size, destination_locators_begin,
                                       destination_locators_end, timeout);
    }
    for (const rtps::Locator_t& d : dests) send_own(d, send_buffer, send_buffer_size);
    return true;
  }
  for (const auto& [at_s, d] : deferred) {
    Pending p;
    p.wall_s = at_s;
    p.remote = *d;
    p.data.assign(send_buffer, send_buffer + send_buffer_size);
    enqueue(std::move(p));
  }
  return true;
}

void ImpairedTransport::receive(frtps::TransportReceiverInterface* next_receiver,
                                const rtps::octet* receive_buffer,
                                std::uint32_t receive_buffer_size,
                                const rtps::Locator_t& local_locator,
                                const rtps::Locator_t& remote_locator) {
  const double wall_s = wall_now_s();
  network::ReceiveVerdict v;
  double wait_wall_s = 0.0;
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    std::string sender;
    Prefix prefix{};
    if (header_prefix(receive_buffer, receive_buffer_size, prefix)) {
      const auto it = state_->hosts.find(prefix);
      if (it != state_->hosts.end()) sender = it->second;
    }
    if (sender.empty()) ++state_->unknown_sender;
    const double sim_s = state_->clock.sim_s(wall_s);
    const double link_s = state_->clock.link_s(wall_s);
    v = state_->impairment.on_receive(sender, sim_s, link_s, receive_buffer_size);
    wait_wall_s = state_->clock.to_wall_s(v.deliver_s - link_s);
  }
  if (v.copies == 0) return;
  if (wait_wall_s <= 0.0) {
    for (int i = 0; i < v.copies; ++i) {
      next_receiver->OnDataReceived(receive_buffer, receive_buffer_size, local_locator,
                                    remote_locator);
    }
    return;
  }
  Pending p;
  p.wall_s = wall_s + wait_wall_s;
  p.next = next_receiver;
  p.local = local_locator;
  p.remote = remote_locator;
  p.data.assign(receive_buffer, receive_buffer + receive_buffer_size);
  p.copies = v.copies;
  enqueue(std::move(p));
}

void ImpairedTransport::enqueue(Pending p) {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    p.seq = seq_++;
    if (p.next == nullptr) ++pending_sends_;
    queue_.push(std::move(p));
  }
  wake_.notify_all();
}

void ImpairedTransport::run() {
  std::unique_lock<std::mutex> lock(queue_mutex_);
  while (!stop_) {
    if (queue_.empty()) {
      wake_.wait(lock);
      continue;
    }
    const double wait_s = queue_.top().wall_s - wall_now_s();
    if (wait_s > 0.0) {
      wake_.wait_for(lock, std::chrono::duration<double>(wait_s));
      continue;
    }
    Pending p = queue_.top();
    queue_.pop();
    // Taken before the queue lock is released, so CloseInputChannel (which purges the queue
    // and then takes it) never returns while this packet is being handed to its receiver.
    std::unique_lock<std::mutex> delivering(deliver_mutex_);
    lock.unlock();
    if (p.next != nullptr) {
      for (int i = 0; i < p.copies; ++i) {
        p.next->OnDataReceived(p.data.data(), static_cast<std::uint32_t>(p.data.size()), p.local,
                               p.remote);
      }
    } else {
      send_own(p.remote, p.data.data(), p.data.size());
    }
    delivering.unlock();
    lock.lock();
    if (p.next == nullptr) --pending_sends_;
  }
}

bool ImpairedTransport::CloseInputChannel(const rtps::Locator_t& locator) {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    std::vector<Pending> keep;
    while (!queue_.empty()) {
      if (queue_.top().next == nullptr || !(queue_.top().local == locator)) {
        keep.push_back(queue_.top());
      }
      queue_.pop();
    }
    for (Pending& p : keep) queue_.push(std::move(p));
  }
  { std::lock_guard<std::mutex> wait_for_delivery(deliver_mutex_); }
  return low_level_transport_->CloseInputChannel(locator);
}

}  // namespace

// Learns prefix -> host from discovery, then forwards to the participant's own listener.
class NetworkEmulation::Listener final : public ForwardingListener {
 public:
  Listener(std::shared_ptr<detail::EmulationState> state,
           eprosima::fastdds::dds::DomainParticipantListener* next)
      : ForwardingListener(next), state_(std::move(state)) {}

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    using Status = rtps::ParticipantDiscoveryInfo;
    if (info.status == Status::DISCOVERED_PARTICIPANT ||
        info.status == Status::CHANGED_QOS_PARTICIPANT) {
      for (auto it = info.info.m_properties.begin(); it != info.info.m_properties.end(); ++it) {
        if (it->first() != kHostProperty) continue;
        const std::string host = it->second();
        if (!fleet::valid_vehicle_name(host)) break;  // from the network: never trusted
        std::lock_guard<std::mutex> lock(state_->mutex);
        state_->hosts[to_prefix(info.info.m_guid.guidPrefix)] = host;
        break;
      }
    }
    // A removed participant keeps its host: a partitioned peer is still known when it is heard.
    ForwardingListener::on_participant_discovery(participant, std::move(info));
  }

 private:
  std::shared_ptr<detail::EmulationState> state_;
};

std::unique_ptr<NetworkEmulation> NetworkEmulation::from_options(const DdsOptions& options,
                                                                 const std::string& host) {
  if (options.network_scenario.empty()) return nullptr;
  return std::make_unique<NetworkEmulation>(network::load_scenario(options.network_scenario), host);
}

NetworkEmulation::NetworkEmulation(network::Scenario scenario, std::string host)
    : state_(std::make_shared<detail::EmulationState>(std::move(scenario), std::move(host))) {}

NetworkEmulation::~NetworkEmulation() = default;

void NetworkEmulation::install(eprosima::fastdds::dds::DomainParticipantQos& qos) const {
  auto& transports = qos.transport();
  if (transports.use_builtin_transports) {
    throw DdsError(
        "network emulation: the participant profile uses Fast DDS's builtin "
        "transports (shared memory among them); give it UDPv4 user transports only");
  }
  for (auto& t : transports.user_transports) {
    if (std::dynamic_pointer_cast<frtps::SharedMemTransportDescriptor>(t)) {
      throw DdsError(
          "network emulation: the participant profile has a shared-memory transport, "
          "which would carry data around the emulated network; use a UDP-only "
          "profile (convoy_participant or convoy_participant_udp)");
    }
    if (!std::dynamic_pointer_cast<frtps::UDPv4TransportDescriptor>(t)) {
      throw DdsError("network emulation: only UDPv4 transports can be emulated");
    }
    t = std::make_shared<ImpairedTransportDescriptor>(t, state_);
  }
  qos.properties().properties().emplace_back(kHostProperty, state_->host, true);
}

eprosima::fastdds::dds::DomainParticipantListener* NetworkEmulation::listener(
    eprosima::fastdds::dds::DomainParticipantListener* next) {
  listener_ = std::make_unique<Listener>(state_, next);
  return listener_.get();
}

void NetworkEmulation::learn_self(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->hosts[to_prefix(prefix)] = state_->host;
}

void NetworkEmulation::set_clock(double sim_s, double warp) {
  const double wall_s = wall_now_s();
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->clock.update(sim_s, warp, wall_s);
}

const std::string& NetworkEmulation::host() const {
  return state_->host;
}

const network::Scenario& NetworkEmulation::scenario() const {
  return state_->impairment.scenario();
}

EmulationCounters NetworkEmulation::counters() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  EmulationCounters c;
  for (const auto& [sender, l] : state_->impairment.link_counters()) {
    c.received += l.received;
    c.received_bytes += l.received_bytes;
    c.cut += l.cut;
    c.lost += l.lost;
    c.delayed += l.delayed;
    c.duplicated += l.duplicated;
  }
  const network::SendCounters& s = state_->impairment.send_counters();
  c.sent_datagrams = s.datagrams;
  c.sent_bytes = s.bytes;
  c.shaped = s.shaped;
  c.cap_dropped = s.cap_dropped;
  c.unknown_sender = state_->unknown_sender;
  c.send_errors = state_->send_errors;
  return c;
}

std::map<std::string, network::LinkCounters> NetworkEmulation::link_counters() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return state_->impairment.link_counters();
}

std::string NetworkEmulation::stats() const {
  const EmulationCounters c = counters();
  std::string out;
  const auto add = [&out](const char* key, std::uint64_t value) {
    if (!out.empty()) out += ' ';
    out += key;
    out += '=';
    out += std::to_string(value);
  };
  add("net_received", c.received);
  add("net_received_bytes", c.received_bytes);
  add("net_cut", c.cut);
  add("net_lost", c.lost);
  add("net_delayed", c.delayed);
  add("net_duplicated", c.duplicated);
  add("net_unknown_sender", c.unknown_sender);
  add("net_sent", c.sent_datagrams);
  add("net_sent_bytes", c.sent_bytes);
  add("net_shaped", c.shaped);
  add("net_cap_dropped", c.cap_dropped);
  add("net_send_errors", c.send_errors);
  return out;
}

}  // namespace convoy::dds
