// Crystal optics, shared by crystal.frag and the test probe: Fresnel at the air/crystal boundary
// (Schlick or exact), faceted normals, the exit point on the bounding sphere, and the internal
// path as a loop. The includer defines `vec3 crystal_environment(vec3 dir)` (radiance arriving
// from `dir`).
#ifndef MEDUSA_CRYSTAL_GLSL
#define MEDUSA_CRYSTAL_GLSL

vec3 crystal_environment(vec3 dir);

float crystal_f0(float n)
{
    float r = (1.0 - n) / (1.0 + n);
    return r * r;
}

float crystal_schlick(float cosOutside, float F0)
{
    float base = 1.0 - clamp(cosOutside, 0.0, 1.0);
    float e = base * base * base * base * base;
    return e + F0 * (1.0 - e);
}

// Unpolarized dielectric Fresnel between air (cosine cosOutside) and index n (cosine cosInside).
// The same for either direction of travel.
float crystal_fresnel_exact(float cosOutside, float cosInside, float n)
{
    float rs = (cosOutside - n * cosInside) / (cosOutside + n * cosInside);
    float rp = (n * cosOutside - cosInside) / (n * cosOutside + cosInside);
    return 0.5 * (rs * rs + rp * rp);
}

// Reflectance at a boundary given both cosines. Schlick takes the outside angle on both sides of
// the crystal: with the inside angle it underestimates badly and never reaches 1 at the critical
// angle.
float crystal_fresnel(float cosOutside, float cosInside, float n, bool exact)
{
    return exact ? crystal_fresnel_exact(cosOutside, cosInside, n) : crystal_schlick(cosOutside, crystal_f0(n));
}

// Light arriving at the surface from outside at cosine cosOutside: the reflected fraction.
float crystal_entry_fresnel(float cosOutside, float n, bool exact)
{
    float sinInside2 = (1.0 - cosOutside * cosOutside) / (n * n);
    return crystal_fresnel(cosOutside, sqrt(max(1.0 - sinInside2, 0.0)), n, exact);
}

// Light inside hitting the surface at cosine cosInside: x = the part transmitted out, y = the part
// reflected back in. Beyond the critical angle (total internal reflection) x = 0 and y = 1.
vec2 crystal_exit_split(float cosInside, float n, bool exact)
{
    float sinOutside2 = n * n * (1.0 - cosInside * cosInside);
    if (sinOutside2 >= 1.0) return vec2(0.0, 1.0);
    float F = crystal_fresnel(sqrt(1.0 - sinOutside2), cosInside, n, exact);
    return vec2(1.0 - F, F);
}

vec3 crystal_facet_normal(vec3 N, float facetSize)
{
    if (facetSize <= 0.0) return N;
    vec3 rounded = round(N * facetSize);
    return dot(rounded, rounded) > 0.0 ? normalize(rounded) : N;
}

// Distance along unit `dir` from `origin` (inside, or on, the sphere) to where it leaves.
float crystal_sphere_exit(vec3 origin, vec3 dir, vec3 centre, float radius)
{
    vec3 o = origin - centre;
    float b = dot(o, dir);
    float c = dot(o, o) - radius * radius;
    return max(-b + sqrt(max(b * b - c, 0.0)), 0.0);
}

struct CrystalMedium {
    vec3 centre;
    float radius;
    vec3 absorption;  // per world unit, per channel
    float ior;
    float facetSize;  // 0 = the smooth sphere's normals
    int segments;     // internal segments traced
    bool exact;       // exact Fresnel instead of Schlick
};

// Radiance leaving towards the eye (direction V) from surface point P with outward normal N,
// without the light sources' highlight: the talk's nested sum
//   F0 cube0 + (1 - F0) e^{-t1 a} ((1 - F1) cube1 + F1 e^{-t2 a} ((1 - F2) cube2 + ...))
// unrolled as a loop with a running throughput. What is still inside after the last segment is
// dropped.
vec3 crystal_radiance(vec3 P, vec3 V, vec3 N, CrystalMedium m)
{
    float cosV = dot(N, V);
    if (cosV < 1e-3) {  // interpolated normals can face slightly away at the silhouette
        N = normalize(N + V * (1e-3 - cosV));
        cosV = dot(N, V);
    }
    vec3 T0 = refract(-V, N, 1.0 / m.ior);
    float F0 = crystal_fresnel(cosV, -dot(T0, N), m.ior, m.exact);
    vec3 result = F0 * crystal_environment(reflect(-V, N));
    vec3 throughput = vec3(1.0 - F0);
    vec3 p = P;
    vec3 dir = T0;
    for (int k = 1; k <= m.segments; ++k) {
        float t = crystal_sphere_exit(p, dir, m.centre, m.radius);
        p += t * dir;
        throughput *= exp(-t * m.absorption);
        vec3 sphereN = normalize(p - m.centre);
        vec3 Nk = crystal_facet_normal(sphereN, m.facetSize);
        if (dot(dir, Nk) <= 1e-4) Nk = sphereN;  // a facet the ray cannot be hitting from inside
        float cosInside = dot(dir, Nk);
        vec2 split = crystal_exit_split(cosInside, m.ior, m.exact);
        if (split.x > 0.0) result += throughput * split.x * crystal_environment(refract(dir, -Nk, m.ior));
        throughput *= split.y;
        dir = reflect(dir, Nk);
        if (dot(dir, sphereN) > 0.0) dir = reflect(dir, sphereN);  // keep the path inside the sphere
    }
    return result;
}

#endif
