#include <QElapsedTimer>

#include "QtTestEnvironment.h"

// Registered during static initialisation so gtest_main's RUN_ALL_TESTS sets it up first.
static ::testing::Environment* const kQtEnvironment =
    ::testing::AddGlobalTestEnvironment(new parley::widgets::testing::QtTestEnvironment);
