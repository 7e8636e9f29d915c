// Writer<T> and Reader<T>: validate, convert, hand to the untyped cores;
// explicit instantiations for the messages of protocol.h.
#include <string>

#include "convert.h"
#include "endpoint.h"
#include "flatslide/transport.h"
#include "topics.h"

namespace flatslide::transport {

template <class T>
Writer<T>::Writer() = default;
template <class T>
Writer<T>::~Writer() = default;
template <class T>
Writer<T>::Writer(Writer&&) noexcept = default;
template <class T>
Writer<T>& Writer<T>::operator=(Writer&&) noexcept = default;
template <class T>
Writer<T>::Writer(std::unique_ptr<detail::WriterCore> core) : core_(std::move(core)) {}

template <class T>
bool Writer<T>::write(const T& message) {
  if (!core_) {
    error_ = "write on an empty Writer";
    return false;
  }
  if (std::string e = protocol::validate(message); !e.empty()) {
    error_ = core_->topic() + ": not sent, invalid: " + e;
    return false;
  }
  auto& sample = *static_cast<typename detail::Idl<T>::type*>(core_->scratch());
  to_idl(message, sample);
  error_ = core_->write(&sample);
  return error_.empty();
}

template <class T>
bool Writer<T>::wait_acknowledged(std::chrono::milliseconds timeout) {
  return core_ && core_->wait_acknowledged(timeout);
}

template <class T>
int Writer<T>::matched() const {
  return core_ ? core_->matched() : 0;
}

template <class T>
const std::string& Writer<T>::topic() const {
  static const std::string none;
  return core_ ? core_->topic() : none;
}

template <class T>
Reader<T>::Reader() = default;
template <class T>
Reader<T>::~Reader() = default;
template <class T>
Reader<T>::Reader(Reader&&) noexcept = default;
template <class T>
Reader<T>& Reader<T>::operator=(Reader&&) noexcept = default;
template <class T>
Reader<T>::Reader(std::unique_ptr<detail::ReaderCore> core)
    : core_(std::move(core)), undecodable_seen_(core_ ? core_->undecodable() : 0) {}

template <class T>
void Reader<T>::count_undecodable() {
  const uint64_t n = core_->undecodable();
  if (n <= undecodable_seen_) return;
  rejected_ += n - undecodable_seen_;
  rejection_ = core_->topic() + ": dropped " + std::to_string(n - undecodable_seen_) +
               " undecodable sample(s), the last: " + core_->last_undecodable();
  undecodable_seen_ = n;
}

template <class T>
bool Reader<T>::take(T& out) {
  if (!core_) return false;
  const auto& sample = *static_cast<const typename detail::Idl<T>::type*>(core_->scratch());
  count_undecodable();  // once per call: a mutex, not on every sample
  while (core_->take()) {
    std::string e;
    if (sample.protocol_version() == detail::kUndecodable) {
      e = "undecodable payload (CDR)";
    } else if (sample.protocol_version() != protocol::kProtocolVersion) {
      e = "protocol_version " + std::to_string(sample.protocol_version()) + " (expected " +
          std::to_string(protocol::kProtocolVersion) + ")";
    } else if (e = from_idl(sample, out); !e.empty()) {
      e = "conversion failed: " + e;
    } else if (e = protocol::validate(out); !e.empty()) {
      e = "invalid: " + e;
    } else {
      return true;
    }
    ++rejected_;
    rejection_ = core_->topic() + ": dropped a sample from writer " + core_->sender() + ": " + e;
  }
  count_undecodable();
  return false;
}

template <class T>
bool Reader<T>::wait(std::chrono::milliseconds timeout) {
  return core_ && core_->wait(timeout);
}

template <class T>
int Reader<T>::matched() const {
  return core_ ? core_->matched() : 0;
}

template <class T>
int Reader<T>::alive_writers() const {
  return core_ ? core_->alive_writers() : 0;
}

template <class T>
const std::string& Reader<T>::topic() const {
  static const std::string none;
  return core_ ? core_->topic() : none;
}

#define FLATSLIDE_TRANSPORT_INSTANTIATE(T) \
  template class Writer<protocol::T>;      \
  template class Reader<protocol::T>;
FLATSLIDE_TRANSPORT_INSTANTIATE(TransitionBatch)
FLATSLIDE_TRANSPORT_INSTANTIATE(EpisodeResult)
FLATSLIDE_TRANSPORT_INSTANTIATE(WeightsPacket)
FLATSLIDE_TRANSPORT_INSTANTIATE(CurriculumBroadcast)
FLATSLIDE_TRANSPORT_INSTANTIATE(SampleRequest)
FLATSLIDE_TRANSPORT_INSTANTIATE(SampleReply)
FLATSLIDE_TRANSPORT_INSTANTIATE(Command)
FLATSLIDE_TRANSPORT_INSTANTIATE(StatusReport)
FLATSLIDE_TRANSPORT_INSTANTIATE(EvalReport)
#undef FLATSLIDE_TRANSPORT_INSTANTIATE

}  // namespace flatslide::transport
