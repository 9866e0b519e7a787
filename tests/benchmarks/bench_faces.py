"""Faces at scale: enrolment time per photo, search over 1,000,000 encodings, memory per million.

Enrolment: ``encoders.find_faces`` + ``encoders.encode`` on real photos (ORL images and 640 x 360 video
frames of shared/datasets/video): "full" (the face found, the 8 dlib templates, the 5.2 ROI, the 5.3
SIFT windows) and "upload request" (what POST /api/persons/{id}/photos computes before answering: the
face, the clean template, ROI and SIFT; the 7 condition templates follow after the commit), against the
named baseline "plain dlib": find the face and compute the one clean embedding.

Search: the embedding search over G encodings (default 1,000,000) of 128 floats. Real embeddings are
only 400 (ORL): the gallery is those of ORL images 1 (40 persons) plus G - 40 vectors drawn from a
Gaussian fitted to the 160 ORL embeddings (images 1-4) (mean and covariance), so distances are spread like real
ones; the probes are the embeddings of ORL images 2-4, whose true match is in the gallery. Exact search
three ways, in one run: the baseline ``np.linalg.norm(G - q)`` (what a first implementation does, and
what ``matching.embedding_scores`` does over the cached gallery); squared distances from one float32
matrix product with precomputed norms; the same over float16 storage in chunks. Each returns the
top 30; recall@30 of each against the float64 exact answer, and the rank-1 of the real probes.
Beside them faiss-cpu (a test dependency): its exact IndexFlatL2 and the approximate IndexIVFFlat
(1024 lists, 8, 32 or 128 probed), recall measured the same way.
Memory: bytes per million encodings of each storage, and of all 8 templates.

Goals (issue 21): enrolment <= 300 ms per photo; search p95 <= 50 ms in-process at 1,000,000.
Run: python tests/benchmarks/bench_faces.py [--gallery 1000000] [--queries 60]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import cv2  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from app.faces import embedding, encoders  # noqa: E402
from app.faces.dataset import load_faceset  # noqa: E402

VIDEO = Path(__file__).resolve().parents[3] / "shared" / "datasets" / "video"
K = 30
IVF_LISTS = 1024
IVF_PROBES = (8, 32, 128)


def percentile(values: list[float], q: float) -> float:
    return float(np.percentile(np.asarray(values), q))


def video_frames(count: int) -> list[np.ndarray]:
    frames = []
    for name in ("single_face.mp4", "WolfgangLanger_Pexels.mp4"):
        capture = cv2.VideoCapture(str(VIDEO / name))
        step = 0
        while len(frames) < count and capture.isOpened():
            ok, frame = capture.read()
            if not ok:
                break
            step += 1
            if step % 15 == 0:
                frames.append(cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY))
        if len(frames) >= count:
            break
    return frames


def bench_enrolment(photos: list[tuple[str, np.ndarray]]) -> None:
    print("== enrolment per photo (ms): full (8 templates + ROI + SIFT) vs baseline plain dlib (face + 1 embedding)")
    for kind in sorted({k for k, _ in photos}):
        full, plain, request, parts = [], [], [], {"find": [], "embedding": [], "roi+sift": []}
        for k, image in photos:
            if k != kind:
                continue
            t0 = time.perf_counter()
            found = encoders.find_faces(image)
            t1 = time.perf_counter()
            if not found.locations:
                continue
            embedding.embed(found.work, found.locations[0])
            plain.append((time.perf_counter() - t0) * 1000)
            t2 = time.perf_counter()
            encoders.encode(found.work, found.locations[0], ("embedding",))
            t3 = time.perf_counter()
            encoders.encode(found.work, found.locations[0], ("roi", "sift"))
            t4 = time.perf_counter()
            full.append((t1 - t0 + t4 - t2) * 1000)
            t5 = time.perf_counter()
            encoders.encode(found.work, found.locations[0], templates=False)
            request.append((t1 - t0 + time.perf_counter() - t5) * 1000)
            parts["find"].append((t1 - t0) * 1000)
            parts["embedding"].append((t3 - t2) * 1000)
            parts["roi+sift"].append((t4 - t3) * 1000)
        print(f"{kind:>22}: n={len(full)}  full p50 {percentile(full, 50):7.1f}  p95 {percentile(full, 95):7.1f}   "
              f"baseline p50 {percentile(plain, 50):6.1f}  p95 {percentile(plain, 95):6.1f}   "
              f"ratio {percentile(full, 50) / percentile(plain, 50):4.1f}x   "
              f"upload request (clean template, ROI, SIFT; the 7 others after the commit) p50 "
              f"{percentile(request, 50):6.1f}  p95 {percentile(request, 95):6.1f}  "
              f"ratio {percentile(request, 50) / percentile(plain, 50):4.2f}x   "
              f"(find {percentile(parts['find'], 50):.1f}, 8 embeddings {percentile(parts['embedding'], 50):.1f}, "
              f"roi+sift {percentile(parts['roi+sift'], 50):.1f})")


def top_k(d2: np.ndarray, k: int = K) -> np.ndarray:
    part = np.argpartition(d2, k)[:k]
    return part[np.argsort(d2[part], kind="stable")]


def search_norm(gallery: np.ndarray, q: np.ndarray) -> np.ndarray:
    return top_k(np.linalg.norm(gallery - q, axis=1))


def search_matmul(gallery: np.ndarray, norms: np.ndarray, q: np.ndarray) -> np.ndarray:
    return top_k(norms - 2.0 * (gallery @ q))


def search_half(gallery16: np.ndarray, norms: np.ndarray, q: np.ndarray, chunk: int = 65_536) -> np.ndarray:
    dots = np.empty(len(gallery16), np.float32)
    for start in range(0, len(gallery16), chunk):
        dots[start:start + chunk] = gallery16[start:start + chunk].astype(np.float32) @ q
    return top_k(norms - 2.0 * dots)


def bench_search(real: np.ndarray, real_persons: np.ndarray, probes: np.ndarray, probe_persons: np.ndarray,
                 size: int, queries: int, seed: int = 21) -> None:
    rng = np.random.default_rng(seed)
    fit = np.concatenate([real, probes])  # 160 real embeddings: a full-rank 128 x 128 covariance
    mean, cov = fit.mean(axis=0), np.cov(fit.T)
    t0 = time.perf_counter()
    synthetic = rng.multivariate_normal(mean, cov, size=size - len(real_persons), method="cholesky").astype(np.float32)
    gallery = np.concatenate([real, synthetic]).astype(np.float32)
    persons = np.concatenate([real_persons, np.full(len(synthetic), -1)])
    built = time.perf_counter() - t0
    norms = (gallery.astype(np.float64) ** 2).sum(axis=1).astype(np.float32)
    gallery16 = gallery.astype(np.float16)
    print(f"== search over {len(gallery):,} encodings x 128 (gallery drawn in {built:.1f} s); top {K}; "
          f"{queries} queries")
    order = rng.permutation(len(probes))[:queries]
    exact = {int(i): top_k(((gallery.astype(np.float64) - probes[i]) ** 2).sum(axis=1)) for i in order[:10]}
    ways = {
        "baseline norm(G - q) f32": lambda q: search_norm(gallery, q),
        "matmul f32 + norms": lambda q: search_matmul(gallery, norms, q),
        "matmul f16 storage, chunks": lambda q: search_half(gallery16, norms, q),
        "matched: 2 x matmul f32": lambda q: top_k((norms - 2.0 * (gallery @ q)) + (norms - 2.0 * (gallery @ q))),
    }
    memory = {"baseline norm(G - q) f32": gallery.nbytes + gallery.nbytes,  # the G - q temporary
              "matmul f32 + norms": gallery.nbytes + norms.nbytes,
              "matmul f16 storage, chunks": gallery16.nbytes + norms.nbytes,
              "matched: 2 x matmul f32": 2 * gallery.nbytes + norms.nbytes}
    try:
        import faiss
    except ImportError:
        faiss = None
        print("  (faiss-cpu not installed: the approximate index is not measured)")
    if faiss is not None:
        faiss.omp_set_num_threads(1)  # one query at a time on one core, like the numpy ways
        t = time.perf_counter()
        flat = faiss.IndexFlatL2(128)
        flat.add(gallery)
        print(f"  faiss IndexFlatL2 built in {time.perf_counter() - t:.1f} s")
        t = time.perf_counter()
        quantiser = faiss.IndexFlatL2(128)
        ivf = faiss.IndexIVFFlat(quantiser, 128, IVF_LISTS)
        faiss.omp_set_num_threads(2)
        ivf.train(gallery[rng.choice(len(gallery), 40 * IVF_LISTS, replace=False)])
        ivf.add(gallery)
        faiss.omp_set_num_threads(1)
        print(f"  faiss IndexIVFFlat ({IVF_LISTS} lists) trained and filled in {time.perf_counter() - t:.1f} s")

        def run_faiss(index, q: np.ndarray) -> np.ndarray:
            return index.search(q[None, :], K)[1][0]

        ways["faiss IndexFlatL2 (exact)"] = lambda q: run_faiss(flat, q)
        memory["faiss IndexFlatL2 (exact)"] = gallery.nbytes
        for nprobe in IVF_PROBES:
            def probe_ivf(q: np.ndarray, nprobe: int = nprobe) -> np.ndarray:
                ivf.nprobe = nprobe
                return run_faiss(ivf, q)
            ways[f"faiss IVFFlat nprobe {nprobe}"] = probe_ivf
            memory[f"faiss IVFFlat nprobe {nprobe}"] = gallery.nbytes + len(gallery) * 8
    timings: dict[str, list[float]] = {}
    for name, run in ways.items():
        times, recall, rank1 = [], [], 0
        for i in order:
            q = probes[i].astype(np.float32)
            t = time.perf_counter()
            found = run(q)
            times.append((time.perf_counter() - t) * 1000)
            if int(i) in exact:
                recall.append(len(set(found.tolist()) & set(exact[int(i)].tolist())) / K)
            rank1 += persons[found[0]] == probe_persons[i]
        timings[name] = times
        per_million = memory[name] / len(gallery) * 1_000_000 / 2**20
        print(f"{name:>28}: p50 {percentile(times, 50):6.1f} ms  p95 {percentile(times, 95):6.1f} ms  "
              f"recall@{K} {np.mean(recall):.3f}  real-probe rank-1 {rank1 / len(order):.3f}  "
              f"memory {per_million:6.0f} MiB per million")
    base = percentile(timings["baseline norm(G - q) f32"], 95)
    for name in list(ways)[1:]:
        print(f"  p95 ratio {name} / baseline: {percentile(timings[name], 95) / base:.3f}")
    templates = len(embedding.TEMPLATE_CONDITIONS)
    print(f"  all {templates} templates per photo: f32 {templates * 128 * 4 * 1e6 / 2**20:.0f} MiB, f16 "
          f"{templates * 128 * 2 * 1e6 / 2**20:.0f} MiB per million photos (one template set: 488 MiB f32)")
    print("  (the 'matched' way times two products over the gallery, as a probe with one condition needs; "
          "both run on the clean matrix here)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gallery", type=int, default=1_000_000)
    parser.add_argument("--queries", type=int, default=60)
    parser.add_argument("--enrol-orl", type=int, default=20)
    parser.add_argument("--enrol-video", type=int, default=10)
    args = parser.parse_args()
    orl = load_faceset()
    step = max(1, len(orl) // max(1, args.enrol_orl))
    photos = [("ORL 92x112", orl.images[i]) for i in range(0, len(orl), step)][:args.enrol_orl]
    photos += [("video frame 640x360", f) for f in video_frames(args.enrol_video)]
    if photos:
        bench_enrolment(photos)

    first = np.flatnonzero(orl.numbers == 1)
    probe_rows = np.flatnonzero(np.isin(orl.numbers, (2, 3, 4)))
    t = time.perf_counter()
    real = np.stack([embedding.embed(orl.images[i]) for i in first]).astype(np.float32)
    probes = np.stack([embedding.embed(orl.images[i]) for i in probe_rows]).astype(np.float32)
    print(f"(real embeddings: {len(first) + len(probe_rows)} ORL images in {time.perf_counter() - t:.1f} s)")
    bench_search(real, orl.persons[first], probes, orl.persons[probe_rows], args.gallery, args.queries)


if __name__ == "__main__":
    main()
