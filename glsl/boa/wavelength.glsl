// Wavelength (nm) to linear sRGB: the multi-lobe fit of the CIE 1931 2-degree colour-matching
// functions by Wyman, Sloan and Shirley (JCGT 2(2), 2013), then XYZ -> linear sRGB (D65).
// Out-of-gamut negatives are clamped. tests/gpu/test_boa.cpp ports it to find each channel's peak.
#ifndef MEDUSA_WAVELENGTH_GLSL
#define MEDUSA_WAVELENGTH_GLSL

float cie_lobe(float x, float mu, float sigmaBelow, float sigmaAbove)
{
    float t = (x - mu) / (x < mu ? sigmaBelow : sigmaAbove);
    return exp(-0.5 * t * t);
}

vec3 wavelength_to_xyz(float nm)
{
    float x = 1.056 * cie_lobe(nm, 599.8, 37.9, 31.0) + 0.362 * cie_lobe(nm, 442.0, 16.0, 26.7)
            - 0.065 * cie_lobe(nm, 501.1, 20.4, 26.2);
    float y = 0.821 * cie_lobe(nm, 568.8, 46.9, 40.5) + 0.286 * cie_lobe(nm, 530.9, 16.3, 31.1);
    float z = 1.217 * cie_lobe(nm, 437.0, 11.8, 36.0) + 0.681 * cie_lobe(nm, 459.0, 26.0, 13.8);
    return vec3(x, y, z);
}

vec3 wavelength_to_rgb(float nm)
{
    if (nm < 380.0 || nm > 780.0) return vec3(0.0);
    vec3 c = wavelength_to_xyz(nm);
    vec3 rgb = vec3( 3.2406 * c.x - 1.5372 * c.y - 0.4986 * c.z,
                    -0.9689 * c.x + 1.8758 * c.y + 0.0415 * c.z,
                     0.0557 * c.x - 0.2040 * c.y + 1.0570 * c.z);
    return max(rgb, vec3(0.0));
}

#endif
