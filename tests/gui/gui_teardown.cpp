// Deletes the tests' QApplication when the test run ends, inside Catch's session, while every
// static of the process (Qt's thread-local storage among them) is still alive.

// The listener base classes are in the single header only with this defined.
#define CATCH_CONFIG_EXTERNAL_INTERFACES
#include <catch2/catch.hpp>

#include <QApplication>

namespace {

struct QtApplicationTeardown : Catch::TestEventListenerBase {
  using TestEventListenerBase::TestEventListenerBase;
  void testRunEnded(const Catch::TestRunStats& stats) override {
    delete QCoreApplication::instance();
    TestEventListenerBase::testRunEnded(stats);
  }
};

} // namespace

CATCH_REGISTER_LISTENER(QtApplicationTeardown)
