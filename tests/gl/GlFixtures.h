#pragma once
// Fixtures for the GL tests: a deterministic bumpy sphere (so baselines do not depend on the
// procedural head's evolution), image comparison with a tolerance, and the skip rule.
#include <QCoreApplication>
#include <QDir>
#include <QImage>
#include <cmath>
#include <gtest/gtest.h>

#include "parley/base/Mesh.h"

namespace parley::widgets::testing {

#define PARLEY_REQUIRE_DISPLAY()                                                                          \
    do {                                                                                                  \
        if (!QCoreApplication::instance()) GTEST_SKIP() << "no display: run the gl tests under xvfb-run"; \
    } while (0)

inline parley::Mesh bumpySphere(int rows, int columns, float radius = 0.1f) {
    parley::Mesh m;
    for (int r = 0; r <= rows; ++r) {
        const double theta = M_PI * r / rows;
        for (int c = 0; c < columns; ++c) {
            const double phi = 2 * M_PI * c / columns;
            const double bump = 1.0 + 0.08 * std::sin(5 * theta) * std::cos(3 * phi);
            m.positions.push_back(float(radius * bump * std::sin(theta) * std::sin(phi)));
            m.positions.push_back(float(radius * bump * std::cos(theta)));
            m.positions.push_back(float(radius * bump * std::sin(theta) * std::cos(phi)));
        }
    }
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) {
            const auto a = std::uint32_t(r * columns + c), b = std::uint32_t(r * columns + (c + 1) % columns);
            m.addFace({a, a + std::uint32_t(columns), b + std::uint32_t(columns), b});  // quads
        }
    return m;
}

struct ImageDiff {
    double meanAbs = 0;      // mean absolute channel difference, 0..255
    double badFraction = 0;  // pixels with any channel off by more than 32
};

inline ImageDiff compareImages(const QImage& a0, const QImage& b0) {
    const QImage a = a0.convertToFormat(QImage::Format_RGB32), b = b0.convertToFormat(QImage::Format_RGB32);
    ImageDiff d;
    if (a.size() != b.size()) {
        d.meanAbs = 255;
        d.badFraction = 1;
        return d;
    }
    double sum = 0;
    long bad = 0;
    for (int y = 0; y < a.height(); ++y) {
        const QRgb* pa = reinterpret_cast<const QRgb*>(a.constScanLine(y));
        const QRgb* pb = reinterpret_cast<const QRgb*>(b.constScanLine(y));
        for (int x = 0; x < a.width(); ++x) {
            const int dr = std::abs(qRed(pa[x]) - qRed(pb[x])), dg = std::abs(qGreen(pa[x]) - qGreen(pb[x])),
                      db = std::abs(qBlue(pa[x]) - qBlue(pb[x]));
            sum += dr + dg + db;
            if (std::max({dr, dg, db}) > 32) ++bad;
        }
    }
    d.meanAbs = sum / (3.0 * a.width() * a.height());
    d.badFraction = double(bad) / (a.width() * a.height());
    return d;
}

// Compares with baselines/<name>.png. PARLEY_UPDATE_BASELINES=1 rewrites the baseline; on a
// mismatch (or a missing baseline) the actual image is written beside the build for inspection.
inline void expectMatchesBaseline(const QImage& actual, const QString& name) {
    const QString baseline = QStringLiteral(PARLEY_GL_BASELINE_DIR) + QLatin1Char('/') + name + QStringLiteral(".png");
    if (qEnvironmentVariableIntValue("PARLEY_UPDATE_BASELINES") == 1) {
        ASSERT_TRUE(actual.save(baseline)) << baseline.toStdString();
        return;
    }
    const QString outDir = QStringLiteral(PARLEY_BINARY_DIR) + QStringLiteral("/gl-actual");
    const QImage expected(baseline);
    const ImageDiff d = compareImages(actual, expected);
    const bool ok = !expected.isNull() && d.meanAbs < 2.0 && d.badFraction < 0.01;
    if (!ok) {
        QDir().mkpath(outDir);
        actual.save(outDir + QLatin1Char('/') + name + QStringLiteral(".png"));
    }
    EXPECT_FALSE(expected.isNull()) << "missing baseline " << baseline.toStdString() << "; actual written to "
                                    << outDir.toStdString() << " (PARLEY_UPDATE_BASELINES=1 blesses it)";
    EXPECT_LT(d.meanAbs, 2.0) << name.toStdString() << ": actual written to " << outDir.toStdString();
    EXPECT_LT(d.badFraction, 0.01) << name.toStdString() << ": actual written to " << outDir.toStdString();
}

}  // namespace parley::widgets::testing
