// The seed document's LowDiscrepancySampleTriangle (Pharr, "Adventures in Sampling Points
// on Triangles (Part 1)", 2019, ../shared/seed/), with Float = float and the smallest
// Point2f it needs, compiled by g++ for lab/benches/regimes.rs: the reference C++ itself,
// not a port. Only the Point2f struct and the slice loop at the end are added.
#include <array>
#include <cstddef>
#include <cstdint>

typedef float Float;

struct Point2f {
    Float x, y;
    Point2f() : x(0), y(0) {}
    Point2f(Float x, Float y) : x(x), y(y) {}
    Point2f operator+(const Point2f &p) const { return Point2f(x + p.x, y + p.y); }
    Point2f operator/(Float d) const { return Point2f(x / d, y / d); }
};

static std::array<Float, 3> LowDiscrepancySampleTriangle(Float u) {
    uint32_t uf = u * (1ull << 32);           // Convert to fixed point
    Point2f A(1, 0), B(0, 1), C(0, 0);        // Barycentrics
    for (int i = 0; i < 16; ++i) {            // For each base-4 digit
        int d = (uf >> (2 * (15 - i))) & 0x3; // Get the digit
        Point2f An, Bn, Cn;
        switch (d) {
        case 0:
            An = (B + C) / 2;
            Bn = (A + C) / 2;
            Cn = (A + B) / 2;
            break;
        case 1:
            An = A;
            Bn = (A + B) / 2;
            Cn = (A + C) / 2;
            break;
        case 2:
            An = (B + A) / 2;
            Bn = B;
            Cn = (B + C) / 2;
            break;
        case 3:
            An = (C + A) / 2;
            Bn = (C + B) / 2;
            Cn = C;
            break;
        }
        A = An;
        B = Bn;
        C = Cn;
    }
    Point2f r = (A + B + C) / 3;
    return { r.x, r.y, 1 - r.x - r.y };
}

// The loop a C++ renderer writes over a buffer of samples (inputs below one: the
// conversion to uint32_t is undefined at 1).
extern "C" void trisample_lab_seed_cpp_slice(const float *u, float (*out)[3], size_t n) {
    for (size_t i = 0; i < n; ++i) {
        std::array<Float, 3> b = LowDiscrepancySampleTriangle(u[i]);
        out[i][0] = b[0];
        out[i][1] = b[1];
        out[i][2] = b[2];
    }
}
