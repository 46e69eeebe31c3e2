#include "env/episode_prefetch.h"

#include <pthread.h>
#include <sched.h>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace parkrl {

struct EpisodePrefetch::Impl {
  std::vector<ParkingEnv*> envs;
  std::mutex mutex;
  std::condition_variable wanted;
  std::deque<int> queue;
  bool stop = false;
  std::thread worker;

  void run() {
    // The lowest class: the thread takes only a core that the step threads
    // leave idle, so it never slows them. A reset that finds its scenario
    // not yet made makes it itself and never waits for this thread. (Linux;
    // elsewhere it keeps its class.)
    sched_param none{};
    pthread_setschedparam(pthread_self(), SCHED_IDLE, &none);
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      wanted.wait(lock, [this] { return stop || !queue.empty(); });
      if (stop) return;
      const int i = queue.front();
      queue.pop_front();
      lock.unlock();
      envs[i]->prepare_next_episode();
      lock.lock();
    }
  }
};

EpisodePrefetch::EpisodePrefetch(std::vector<ParkingEnv*> envs) : impl_(std::make_unique<Impl>()) {
  impl_->envs = std::move(envs);
  impl_->worker = std::thread([this] { impl_->run(); });
}

EpisodePrefetch::~EpisodePrefetch() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stop = true;
  }
  impl_->wanted.notify_all();
  impl_->worker.join();
}

void EpisodePrefetch::request(int i) {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->queue.push_back(i);
  }
  impl_->wanted.notify_one();
}

}  // namespace parkrl
