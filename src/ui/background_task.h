#pragma once
// Runs work on Qt's thread pool and hands what it threw (or nothing) back on the thread of
// `context`: the window's long work (planning, robot moves and jobs) never freezes it.

#include <QFutureWatcher>
#include <QObject>
#include <QtConcurrent>
#include <exception>
#include <functional>

namespace vp {

/// `work` runs on a pool thread; `done` runs afterwards in `context`'s thread with the
/// exception `work` threw, or null. Nothing runs when `context` is gone first: whoever owns
/// what `work` uses waits for the returned future before it goes.
inline QFuture<std::exception_ptr> runInBackground(QObject* context, std::function<void()> work,
                                                   std::function<void(std::exception_ptr)> done) {
    auto* watcher = new QFutureWatcher<std::exception_ptr>(context);
    QObject::connect(watcher, &QFutureWatcher<std::exception_ptr>::finished, context,
                     [watcher, done = std::move(done)] {
                         done(watcher->result());
                         watcher->deleteLater();
                     });
    const QFuture<std::exception_ptr> future =
        QtConcurrent::run([work = std::move(work)]() -> std::exception_ptr {
            try {
                work();
            } catch (...) {
                return std::current_exception();
            }
            return nullptr;
        });
    watcher->setFuture(future);
    return future;
}

}  // namespace vp
