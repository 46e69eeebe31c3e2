// ReplayBuffer: a ring of transitions (raw observations, actions, rewards,
// next observations, terminated) for SAC. Preallocated; not thread-safe.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace parkrl {

class ReplayBuffer {
 public:
  ReplayBuffer(int capacity, int obs_size, int act_size)
      : capacity_(capacity), obs_size_(obs_size), act_size_(act_size),
        obs_(static_cast<size_t>(capacity) * obs_size), next_obs_(obs_.size()),
        actions_(static_cast<size_t>(capacity) * act_size), rewards_(capacity), terminated_(capacity) {}

  void add(const float* obs, const float* action, float reward, const float* next_obs, bool terminated) {
    const size_t i = static_cast<size_t>(next_);
    std::copy(obs, obs + obs_size_, obs_.data() + i * obs_size_);
    std::copy(next_obs, next_obs + obs_size_, next_obs_.data() + i * obs_size_);
    std::copy(action, action + act_size_, actions_.data() + i * act_size_);
    rewards_[i] = reward;
    terminated_[i] = terminated ? 1.0f : 0.0f;
    next_ = (next_ + 1) % capacity_;
    size_ = std::min(size_ + 1, capacity_);
  }

  int size() const { return size_; }
  int capacity() const { return capacity_; }
  const float* obs(int i) const { return obs_.data() + static_cast<size_t>(i) * obs_size_; }
  const float* next_obs(int i) const { return next_obs_.data() + static_cast<size_t>(i) * obs_size_; }
  const float* action(int i) const { return actions_.data() + static_cast<size_t>(i) * act_size_; }
  float reward(int i) const { return rewards_[i]; }
  float terminated(int i) const { return terminated_[i]; }

  // The ring for checkpoints: the first size() rows of each array, and the
  // next row to write.
  int next() const { return next_; }
  std::vector<float> rows(const std::vector<float>& a, int width) const {
    return {a.begin(), a.begin() + static_cast<std::ptrdiff_t>(size_) * width};
  }
  std::vector<float> obs_rows() const { return rows(obs_, obs_size_); }
  std::vector<float> next_obs_rows() const { return rows(next_obs_, obs_size_); }
  std::vector<float> action_rows() const { return rows(actions_, act_size_); }
  std::vector<float> reward_rows() const { return rows(rewards_, 1); }
  std::vector<float> terminated_rows() const { return rows(terminated_, 1); }
  // Restores; false when the sizes do not fit this buffer.
  bool restore(int size, int next, const std::vector<float>& obs, const std::vector<float>& next_obs,
               const std::vector<float>& actions, const std::vector<float>& rewards, const std::vector<float>& terminated) {
    if (size < 0 || size > capacity_ || next < 0 || next >= capacity_ ||
        obs.size() != static_cast<size_t>(size) * obs_size_ || next_obs.size() != obs.size() ||
        actions.size() != static_cast<size_t>(size) * act_size_ || rewards.size() != static_cast<size_t>(size) ||
        terminated.size() != rewards.size()) {
      return false;
    }
    std::copy(obs.begin(), obs.end(), obs_.begin());
    std::copy(next_obs.begin(), next_obs.end(), next_obs_.begin());
    std::copy(actions.begin(), actions.end(), actions_.begin());
    std::copy(rewards.begin(), rewards.end(), rewards_.begin());
    std::copy(terminated.begin(), terminated.end(), terminated_.begin());
    size_ = size;
    next_ = next;
    return true;
  }

 private:
  int capacity_, obs_size_, act_size_;
  int next_ = 0, size_ = 0;
  std::vector<float> obs_, next_obs_, actions_, rewards_, terminated_;
};

}  // namespace parkrl
