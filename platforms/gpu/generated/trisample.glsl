// trisample.wgsl translated to GLSL 4.50 by naga 31 (platforms/gpu/generate.sh).
// Generated: do not edit. The functions return the bits of the Rust crate
// trisample's functions of the same name (docs/gpu.md).

uint trisample_unzip(uint x0_) {
    uint x = 0u;
    uint t = 0u;
    x = x0_;
    uint _e2 = x;
    uint _e3 = x;
    t = ((_e2 ^ (_e3 >> 1u)) & 572662306u);
    uint _e10 = x;
    uint _e11 = t;
    uint _e13 = t;
    x = ((_e10 ^ _e11) ^ (_e13 << 1u));
    uint _e17 = x;
    uint _e18 = x;
    t = ((_e17 ^ (_e18 >> 2u)) & 202116108u);
    uint _e24 = x;
    uint _e25 = t;
    uint _e27 = t;
    x = ((_e24 ^ _e25) ^ (_e27 << 2u));
    uint _e31 = x;
    uint _e32 = x;
    t = ((_e31 ^ (_e32 >> 4u)) & 15728880u);
    uint _e38 = x;
    uint _e39 = t;
    uint _e41 = t;
    x = ((_e38 ^ _e39) ^ (_e41 << 4u));
    uint _e45 = x;
    uint _e46 = x;
    t = ((_e45 ^ (_e46 >> 8u)) & 65280u);
    uint _e52 = x;
    uint _e53 = t;
    uint _e55 = t;
    x = ((_e52 ^ _e53) ^ (_e55 << 8u));
    uint _e59 = x;
    return _e59;
}

uint trisample_zip(uint x0_1) {
    uint x_1 = 0u;
    uint t_1 = 0u;
    x_1 = x0_1;
    uint _e2 = x_1;
    uint _e3 = x_1;
    t_1 = ((_e2 ^ (_e3 >> 8u)) & 65280u);
    uint _e10 = x_1;
    uint _e11 = t_1;
    uint _e13 = t_1;
    x_1 = ((_e10 ^ _e11) ^ (_e13 << 8u));
    uint _e17 = x_1;
    uint _e18 = x_1;
    t_1 = ((_e17 ^ (_e18 >> 4u)) & 15728880u);
    uint _e24 = x_1;
    uint _e25 = t_1;
    uint _e27 = t_1;
    x_1 = ((_e24 ^ _e25) ^ (_e27 << 4u));
    uint _e31 = x_1;
    uint _e32 = x_1;
    t_1 = ((_e31 ^ (_e32 >> 2u)) & 202116108u);
    uint _e38 = x_1;
    uint _e39 = t_1;
    uint _e41 = t_1;
    x_1 = ((_e38 ^ _e39) ^ (_e41 << 2u));
    uint _e45 = x_1;
    uint _e46 = x_1;
    t_1 = ((_e45 ^ (_e46 >> 1u)) & 572662306u);
    uint _e52 = x_1;
    uint _e53 = t_1;
    uint _e55 = t_1;
    x_1 = ((_e52 ^ _e53) ^ (_e55 << 1u));
    uint _e59 = x_1;
    return _e59;
}

uint trisample_xor_scan_down(uint x0_2) {
    uint x_2 = 0u;
    x_2 = x0_2;
    uint _e2 = x_2;
    uint _e3 = x_2;
    x_2 = (_e2 ^ (_e3 >> 1u));
    uint _e7 = x_2;
    uint _e8 = x_2;
    x_2 = (_e7 ^ (_e8 >> 2u));
    uint _e12 = x_2;
    uint _e13 = x_2;
    x_2 = (_e12 ^ (_e13 >> 4u));
    uint _e17 = x_2;
    uint _e18 = x_2;
    x_2 = (_e17 ^ (_e18 >> 8u));
    uint _e22 = x_2;
    uint _e23 = x_2;
    x_2 = (_e22 ^ (_e23 >> 16u));
    uint _e27 = x_2;
    return _e27;
}

uint trisample_nonzero(uint x_3) {
    return ((x_3 | (0u - x_3)) >> 31u);
}

uvec3 trisample_basu_owen_sample(uint u) {
    uint _e2 = trisample_unzip(~(u));
    uint h = (_e2 & 4294901760u);
    uint l = (_e2 << 16u);
    uint _e8 = trisample_xor_scan_down((h & l));
    uint b0_ = ((h + 21845u) - (((h << 1u) | 43690u) & _e8));
    uint b1_ = ((l + 21845u) - (((l << 1u) | 43690u) & _e8));
    uint b2_ = (0u - (b0_ + b1_));
    return uvec3(b0_, b1_, b2_);
}

uint trisample_basu_owen_invert(uvec3 b) {
    uint _e7 = trisample_nonzero(((b.x | b.y) & 65535u));
    uint vertex = (1u ^ _e7);
    uint _e10 = trisample_nonzero(b.z);
    uint b2_1 = (b.z - ((vertex & _e10) << 16u));
    uint b0_1 = (b.x - (((vertex & ~(_e10)) & 1u) << 16u));
    uint high_bits = ((b.y ^ b2_1) & 4294901760u);
    uint low_bits = ((b0_1 ^ b2_1) >> 16u);
    uint _e32 = trisample_zip((high_bits | low_bits));
    return _e32;
}

bool trisample_is_point(uvec3 b_1) {
    bool local = false;
    uint s_1 = (b_1.x + b_1.y);
    uint t_2 = (s_1 + b_1.z);
    uint carries = (uint((s_1 < b_1.x)) + uint((t_2 < s_1)));
    if ((t_2 == 0u)) {
        local = (carries == 1u);
    } else {
        local = false;
    }
    bool _e19 = local;
    return _e19;
}

uvec2 trisample_mul_wide(uint a, uint b_2) {
    uint a0_ = (a & 65535u);
    uint a1_ = (a >> 16u);
    uint b0_2 = (b_2 & 65535u);
    uint b1_1 = (b_2 >> 16u);
    uint p00_ = (a0_ * b0_2);
    uint p01_ = (a0_ * b1_1);
    uint p10_ = (a1_ * b0_2);
    uint p11_ = (a1_ * b1_1);
    uint mid = (p01_ + p10_);
    uint mid_carry = uint((mid < p01_));
    uint lo = (p00_ + (mid << 16u));
    uint lo_carry = uint((lo < p00_));
    uint hi = (((p11_ + (mid >> 16u)) + (mid_carry << 16u)) + lo_carry);
    return uvec2(lo, hi);
}

uvec2 trisample_sub64(uvec2 a_1, uvec2 b_3) {
    uint lo_1 = (a_1.x - b_3.x);
    uint borrow = uint((a_1.x < b_3.x));
    return uvec2(lo_1, ((a_1.y - b_3.y) - borrow));
}

uint trisample_sqrt_fix(uvec2 n, uint s) {
    bool local_1 = false;
    bool local_2 = false;
    bool local_3 = false;
    bool local_4 = false;
    bool local_5 = false;
    uvec2 _e2 = trisample_mul_wide(s, s);
    uvec2 _e3 = trisample_sub64(n, _e2);
    int dh = int(_e3.y);
    if (!((dh > 0))) {
        if ((dh == 0)) {
            local_2 = (_e3.x > s);
        } else {
            local_2 = false;
        }
        bool _e18 = local_2;
        local_1 = _e18;
    } else {
        local_1 = true;
    }
    bool above = local_1;
    if (!((dh < -1))) {
        if ((dh == -1)) {
            local_4 = (_e3.x <= (0u - s));
        } else {
            local_4 = false;
        }
        bool _e35 = local_4;
        local_3 = _e35;
    } else {
        local_3 = true;
    }
    bool below = local_3;
    if (above) {
        local_5 = (s != 4294967295u);
    } else {
        local_5 = false;
    }
    bool _e43 = local_5;
    uint up = uint(_e43);
    uint down = uint(below);
    return ((s + up) - down);
}

uvec3 trisample_square_root_sample(uvec2 u_1) {
    uvec2 n_1 = uvec2(2147483648u, u_1.x);
    uint r0_ = uint(min((sqrt((float(u_1.x) + 0.5)) * 65536.0), 4294967000.0));
    uvec2 _e14 = trisample_mul_wide(r0_, r0_);
    uvec2 _e15 = trisample_sub64(n_1, _e14);
    float df = ((float(int(_e15.y)) * 4294967300.0) + float(_e15.x));
    float c = roundEven((df / (2.0 * float(r0_))));
    uint up_1 = uint(max(c, 0.0));
    uint down_1 = uint(max(-(c), 0.0));
    uint r1_ = ((r0_ + min(up_1, (4294967295u - r0_))) - min(down_1, r0_));
    uint _e42 = trisample_sqrt_fix(n_1, r1_);
    uint _e43 = trisample_sqrt_fix(n_1, _e42);
    uint m_low = ((u_1.y << 1u) | 1u);
    uint m_high = (u_1.y >> 31u);
    uvec2 _e52 = trisample_mul_wide(m_low, _e43);
    uint q_1 = (_e52.y + (m_high * _e43));
    uint c1_ = uint((q_1 < _e52.y));
    uint q2_ = (q_1 + 1u);
    uint c2_ = uint((q2_ < q_1));
    uint b1_2 = ((q2_ >> 1u) | ((c1_ + c2_) << 31u));
    uint b0_3 = (0u - _e43);
    uint b2_2 = (_e43 - b1_2);
    return uvec3(b0_3, b1_2, b2_2);
}

uvec2 trisample_square_root_invert(uvec3 b_4) {
    uint rem = 0u;
    uint q = 0u;
    uint i = 0u;
    bool local_6 = false;
    uint s_2 = (0u - b_4.x);
    bool full = (b_4.x == 0u);
    uvec2 _e7 = trisample_mul_wide(s_2, s_2);
    uint u0_ = (full ? 4294967295u : _e7.y);
    rem = b_4.y;
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            uint _e44 = i;
            i = (_e44 + 1u);
        }
        loop_init = false;
        uint _e17 = i;
        if ((_e17 < 32u)) {
        } else {
            break;
        }
        {
            uint _e20 = rem;
            uint top = (_e20 >> 31u);
            uint _e23 = rem;
            rem = (_e23 << 1u);
            if (!((top == 1u))) {
                uint _e31 = rem;
                local_6 = (_e31 >= s_2);
            } else {
                local_6 = true;
            }
            bool ge = local_6;
            uint _e35 = rem;
            uint _e36 = rem;
            rem = (ge ? (_e36 - s_2) : _e35);
            uint _e39 = q;
            q = ((_e39 << 1u) | uint(ge));
        }
    }
    uint _e47 = q;
    uint u1_ = (full ? b_4.y : ((b_4.y >= s_2) ? 4294967295u : _e47));
    return uvec2(u0_, u1_);
}

uvec3 trisample_low_distortion_sample(uvec2 u_2) {
    bool above_1 = (u_2.x < u_2.y);
    uint a0_1 = (u_2.x >> 1u);
    uvec3 a_4 = uvec3(a0_1, (u_2.y - a0_1), (0u - u_2.y));
    uint v0_1 = max(u_2.x, 1u);
    uint c1_1 = (u_2.y >> 1u);
    uvec3 c_1 = uvec3((v0_1 - c1_1), c1_1, (0u - v0_1));
    return (above_1 ? a_4 : c_1);
}

uint trisample_saturating_add(uint a_2, uint b_5) {
    uint s_3 = (a_2 + b_5);
    return ((s_3 < a_2) ? 4294967295u : s_3);
}

uvec2 trisample_low_distortion_invert(uvec3 b_6) {
    uint _e3 = trisample_saturating_add(b_6.x, b_6.y);
    uint _e6 = trisample_saturating_add(b_6.y, b_6.y);
    uvec2 first = uvec2(_e3, _e6);
    uint _e10 = trisample_saturating_add(b_6.x, b_6.x);
    uvec2 second = uvec2(_e10, _e3);
    return ((b_6.x >= b_6.y) ? first : second);
}

uint trisample_van_der_corput_base4(uint i_1) {
    uint x_7 = bitfieldReverse(i_1);
    return (((x_7 >> 1u) & 1431655765u) | ((x_7 & 1431655765u) << 1u));
}

uint trisample_van_der_corput_base2(uint i_2) {
    return bitfieldReverse(i_2);
}

uint trisample_hash32(uint x0_3) {
    uint x_4 = 0u;
    x_4 = x0_3;
    uint _e2 = x_4;
    uint _e3 = x_4;
    x_4 = (_e2 ^ (_e3 >> 16u));
    uint _e7 = x_4;
    x_4 = (_e7 * 569420461u);
    uint _e10 = x_4;
    uint _e11 = x_4;
    x_4 = (_e10 ^ (_e11 >> 15u));
    uint _e15 = x_4;
    x_4 = (_e15 * 1935289751u);
    uint _e18 = x_4;
    uint _e19 = x_4;
    x_4 = (_e18 ^ (_e19 >> 15u));
    uint _e23 = x_4;
    return _e23;
}

uint trisample_hash32_pair(uint a_3, uint b_7) {
    uint _e4 = trisample_hash32((b_7 + 2654435769u));
    uint _e6 = trisample_hash32((a_3 ^ _e4));
    return _e6;
}

uint trisample_cranley_patterson(uint u_3, uint offset) {
    return (u_3 + offset);
}

uint trisample_digit_xor(uint u_4, uint mask) {
    return (u_4 ^ mask);
}

uint trisample_owen_base2(uint u_5, uint seed) {
    uint x_5 = 0u;
    uint _e2 = trisample_hash32(seed);
    x_5 = bitfieldReverse(u_5);
    uint _e5 = x_5;
    uint _e6 = x_5;
    x_5 = (_e5 ^ (_e6 * 1025551850u));
    uint _e10 = x_5;
    x_5 = (_e10 + _e2);
    uint _e12 = x_5;
    x_5 = (_e12 * ((_e2 >> 16u) | 1u));
    uint _e18 = x_5;
    uint _e19 = x_5;
    x_5 = (_e18 ^ (_e19 * 89287766u));
    uint _e23 = x_5;
    uint _e24 = x_5;
    x_5 = (_e23 ^ (_e24 * 1403136100u));
    uint _e28 = x_5;
    return bitfieldReverse(_e28);
}

uint trisample_swap_packed(uint list, uint i_3, uint j) {
    uint t_3 = (((list >> (2u * i_3)) ^ (list >> (2u * j))) & 3u);
    return ((list ^ (t_3 << (2u * i_3))) ^ (t_3 << (2u * j)));
}

uint trisample_permutation4(uint index) {
    uint list_1 = 0u;
    uint _e5 = trisample_swap_packed(228u, 3u, (index - 4u * (index / 4u)));
    list_1 = _e5;
    uint _e7 = list_1;
    uint _e10 = (index / 4u);
    uint _e13 = trisample_swap_packed(_e7, 2u, (_e10 - 3u * (_e10 / 3u)));
    list_1 = _e13;
    uint _e14 = list_1;
    uint _e18 = trisample_swap_packed(_e14, 1u, (index / 12u));
    return _e18;
}

uint trisample_owen_base4(uint u_6, uint seed_1) {
    uint out_ = 0u;
    uint k_1 = 0u;
    bool loop_init_1 = true;
    while(true) {
        if (!loop_init_1) {
            uint _e54 = k_1;
            k_1 = (_e54 + 1u);
        }
        loop_init_1 = false;
        uint _e6 = k_1;
        if ((_e6 < 16u)) {
        } else {
            break;
        }
        {
            uint _e11 = k_1;
            uint shift = (30u - (2u * _e11));
            uint digit = ((u_6 >> shift) & 3u);
            uint _e21 = k_1;
            uint _e27 = k_1;
            uint key = (((u_6 >> 1u) >> (31u - (2u * _e21))) | (1u << (2u * _e27)));
            uint _e31 = trisample_hash32_pair(key, seed_1);
            uint index_1 = ((((_e31 >> 16u) * 24u) + (((_e31 & 65535u) * 24u) >> 16u)) >> 16u);
            uint _e45 = out_;
            uint _e46 = trisample_permutation4(index_1);
            out_ = (_e45 | (((_e46 >> (2u * digit)) & 3u) << shift));
        }
    }
    uint _e57 = out_;
    return _e57;
}

uint trisample_sobol_dimension1(uint i_4) {
    uint x_6 = 0u;
    x_6 = i_4;
    uint _e2 = x_6;
    uint _e3 = x_6;
    x_6 = (_e2 ^ ((_e3 >> 1u) & 1431655765u));
    uint _e9 = x_6;
    uint _e10 = x_6;
    x_6 = (_e9 ^ ((_e10 >> 2u) & 858993459u));
    uint _e16 = x_6;
    uint _e17 = x_6;
    x_6 = (_e16 ^ ((_e17 >> 4u) & 252645135u));
    uint _e23 = x_6;
    uint _e24 = x_6;
    x_6 = (_e23 ^ ((_e24 >> 8u) & 16711935u));
    uint _e30 = x_6;
    uint _e31 = x_6;
    x_6 = (_e30 ^ ((_e31 >> 16u) & 65535u));
    uint _e37 = x_6;
    return bitfieldReverse(_e37);
}

uvec2 trisample_sobol02(uint i_5) {
    uint _e2 = trisample_sobol_dimension1(i_5);
    return uvec2(bitfieldReverse(i_5), _e2);
}

vec3 trisample_barycentric_to_f32(uvec3 b_8) {
    return (vec3(b_8) * 2.3283064e-10);
}

vec3 trisample_point_f32(uvec3 b_9, vec3 v0_, vec3 v1_, vec3 v2_) {
    vec3 _e4 = trisample_barycentric_to_f32(b_9);
    return (((v0_ * _e4.x) + (v1_ * _e4.y)) + (v2_ * _e4.z));
}

