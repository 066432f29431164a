#!/usr/bin/python3
"""Ray-casting throughput of depthcue against VTK's vtkGPUVolumeRayCastMapper, in one run.

Both render the same volume with the same transfer function, image size, camera and sample
distance (1 voxel) on the same GL driver. depthcue's `bench raycast` prints the framing it
used ("vtk-setup: ..."), and VTK is set up from that line. Prints medians and the ratio.

  scripts/compare-vtk.py [--depthcue build/release/depthcue] [--volume FILE.nrrd]
                         [--frames N] [--sizes 1280x1024,320x240] [--modes dvr,mip]
                         [--light-field protocols/displays/holovizio-96.xml]

Both render the same volume extent: depthcue's box is n * spacing wide per axis, and VTK's data
gets the origin and sample spacing that make its bounds (first to last sample) that same box
(spacing n * s / (n - 1), origin -n * s / 2); opacity unit and sample distances stay depthcue's.

Needs Debian's python3-vtk9 (run with /usr/bin/python3). Only NRRD volumes of uint8 with raw
or gzip encoding are read here (embryo.nrrd is one).
"""
import argparse
import gzip
import os
import re
import statistics
import subprocess
import sys
import time

# Debian's VTK renders through GLX: without an X display, re-run under Xvfb (Mesa llvmpipe,
# the same driver depthcue's EGL context uses here).
if not os.environ.get("DISPLAY") and not os.environ.get("DEPTHCUE_COMPARE_UNDER_XVFB"):
    os.environ["DEPTHCUE_COMPARE_UNDER_XVFB"] = "1"
    os.execvp("xvfb-run", ["xvfb-run", "-a", "-s", "-screen 0 1920x1080x24", sys.executable]
              + sys.argv)
import vtk  # noqa: E402

# depthcue's default benchmark transfer function (bench_raycast.cpp), values normalised.
TF_POINTS = [(0.0, (0.0, 0.0, 0.0, 0.0)), (0.08, (0.6, 0.3, 0.2, 0.0)),
             (0.25, (0.9, 0.6, 0.4, 0.03)), (0.45, (1.0, 0.9, 0.8, 0.3)),
             (1.0, (1.0, 1.0, 1.0, 0.9))]


def read_nrrd_uint8(path):
    data = open(path, "rb").read()
    end = data.index(b"\n\n")
    header = data[:end].decode("ascii", "replace")
    fields = dict(line.split(": ", 1) for line in header.splitlines()[1:]
                  if ": " in line and not line.startswith("#"))
    if fields.get("type") not in ("uint8", "uchar", "unsigned char"):
        sys.exit(f"{path}: only uint8 NRRD is supported here (type: {fields.get('type')})")
    sizes = [int(s) for s in fields["sizes"].split()]
    raw = data[end + 2:]
    if fields.get("encoding") == "gzip":
        raw = gzip.decompress(raw)
    if len(raw) != sizes[0] * sizes[1] * sizes[2]:
        sys.exit(f"{path}: {len(raw)} bytes of data for sizes {sizes}")
    return sizes, raw


def run_depthcue(exe, volume, mode, display, frames):
    cmd = [exe, "bench", "raycast", "--volume", volume, "--mode", mode, "--display", display,
           "--frames", str(frames)]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    ms = float(re.search(r"ms/frame: median ([0-9.]+)", out).group(1))
    setup = re.search(r"vtk-setup: (.*)", out)
    return ms, (dict(kv.split("=") for kv in setup.group(1).split()) if setup else None), out


def vtk_ms(sizes, raw, mode, setup, frames, renders_per_frame=1):
    width, height = int(setup["width"]), int(setup["height"])
    spacing = [float(s) for s in setup["spacing-mm"].split(",")]
    importer = vtk.vtkImageImport()
    importer.CopyImportVoidPointer(raw, len(raw))
    importer.SetDataScalarTypeToUnsignedChar()
    importer.SetNumberOfScalarComponents(1)
    importer.SetWholeExtent(0, sizes[0] - 1, 0, sizes[1] - 1, 0, sizes[2] - 1)
    importer.SetDataExtentToWholeExtent()
    # The same box as depthcue's: depthcue's proxy box is n * s wide (voxel centres half a voxel
    # inside it), VTK's spans its first to its last sample, (n - 1) * spacing. Samples n * s /
    # (n - 1) apart from -n * s / 2 make VTK's box exactly depthcue's, centred on the origin.
    box = [n * s for n, s in zip(sizes, spacing)]
    importer.SetDataSpacing(*[b / max(n - 1, 1) for b, n in zip(box, sizes)])
    importer.SetDataOrigin(*[-b / 2 for b in box])
    colour = vtk.vtkColorTransferFunction()
    opacity = vtk.vtkPiecewiseFunction()
    for value, (r, g, b, a) in TF_POINTS:
        colour.AddRGBPoint(value * 255.0, r, g, b)
        opacity.AddPoint(value * 255.0, a)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    # depthcue's opacities are per voxel (the smallest spacing): the same unit distance here.
    prop.SetScalarOpacityUnitDistance(min(spacing))
    mapper = vtk.vtkGPUVolumeRayCastMapper()
    mapper.SetInputConnection(importer.GetOutputPort())
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetLockSampleDistanceToInputSpacing(0)
    mapper.SetSampleDistance(float(setup["sample-distance-mm"]))
    if mode == "mip":
        mapper.SetBlendModeToMaximumIntensity()
    else:
        mapper.SetBlendModeToComposite()
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetBackground(0, 0, 0)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0, 0, float(setup["distance-mm"]))
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 1, 0)
    camera.SetViewAngle(float(setup["view-angle-deg"]))
    camera.SetClippingRange(10.0, 100000.0)
    window.Render()  # warm-up: uploads the volume, compiles shaders
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        for _ in range(renders_per_frame):
            camera.Azimuth(0.0)  # a modified camera forces a full render
            renderer.Modified()
            window.Render()
        times.append((time.perf_counter() - start) * 1000.0)
    caps = [line for line in window.ReportCapabilities().splitlines()
            if "renderer" in line.lower() or "version" in line.lower()][:2]
    return statistics.median(times), caps


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--depthcue", default="build/release/depthcue")
    parser.add_argument("--volume", default="../shared/data/volumes/embryo.nrrd")
    parser.add_argument("--frames", type=int, default=3)
    parser.add_argument("--sizes", default="1280x1024,320x240")
    parser.add_argument("--modes", default="dvr,mip")
    parser.add_argument("--light-field", default="protocols/displays/holovizio-96.xml")
    args = parser.parse_args()
    sizes, raw = read_nrrd_uint8(args.volume)
    print(f"volume: {args.volume} {sizes[0]}x{sizes[1]}x{sizes[2]}, sample distance 1 voxel")
    lf320 = {}  # mode -> VTK ms per 320x240 render, for the light field comparison
    caps = []
    for mode in args.modes.split(","):
        for size in args.sizes.split(","):
            ours, setup, out = run_depthcue(args.depthcue, args.volume, mode, f"desktop:{size}",
                                            args.frames)
            theirs, caps = vtk_ms(sizes, raw, mode, setup, args.frames)
            if size == "320x240":
                lf320[mode] = theirs
            print(f"{mode:4} {size:>9}: depthcue {ours:9.1f} ms  VTK {theirs:9.1f} ms  "
                  f"ratio VTK/depthcue {theirs / ours:5.2f}x")
            sys.stdout.flush()
    print("VTK GL:", " | ".join(line.strip() for line in caps))
    if args.light_field:
        # Every mode whose 320x240 VTK time was measured: one 3D frame against 96 renders.
        for mode, per_view in lf320.items():
            ours, _, out = run_depthcue(args.depthcue, args.volume, mode, args.light_field,
                                        args.frames)
            views = int(re.search(r"(\d+) views of", out).group(1))
            print(f"{mode:4} light field {views} x 320x240: depthcue {ours:9.1f} ms per 3D frame  "
                  f"VTK {views} x {per_view:.1f} ms = {views * per_view:9.1f} ms  "
                  f"ratio {views * per_view / ours:5.2f}x")
            sys.stdout.flush()


if __name__ == "__main__":
    main()
