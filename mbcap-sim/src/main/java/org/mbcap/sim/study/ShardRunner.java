package org.mbcap.sim.study;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;

/**
 * Flies the runs of one shard of a study side by side on a pool of threads and writes a record
 * of each as it ends. A run with a complete record of this build already in the folder is not
 * flown again, so a rerun of a killed or failed shard flies only what is missing. A run that
 * throws gets a failed record (flown again on the next try) and the others go on.
 */
public final class ShardRunner {

    /**
     * What flying a shard did.
     *
     * @param owned runs of the study in the shard
     * @param recorded of those, runs already recorded by this build, not flown again
     * @param flown runs flown now
     * @param failed ids of the runs flown now that failed, with why
     * @param simulatedSeconds simulated time of the runs flown now [s]
     * @param wallSeconds wall time of the whole shard [s]
     */
    public record Outcome(int owned, int recorded, int flown, List<String> failed,
            double simulatedSeconds, double wallSeconds) {

        /** Copies the failures. */
        public Outcome {
            failed = List.copyOf(failed);
        }
    }

    private ShardRunner() {
    }

    /**
     * Flies the runs of {@code shard} of {@code study} that {@code folder} has no complete
     * record of, on {@code threads} threads, writing a record of each into {@code folder};
     * {@code progress} hears a line as each run ends.
     */
    public static Outcome fly(Study study, List<StudyRun> runs, Shard shard, RecordFolder folder,
            int threads, PrintWriter progress) throws IOException {
        return fly(study, runs, shard, folder, threads, line -> {
            synchronized (progress) {
                progress.println(line.strip());
                progress.flush();
            }
        });
    }

    /**
     * As {@link #fly(Study, List, Shard, RecordFolder, int, PrintWriter)}, {@code progress}
     * hearing "run N of M" as each run ends (from the pool's threads, one at a time); the
     * caller ends its progress line once this returns (a ProgressLine: live on a terminal,
     * a plain line now and then in a file).
     */
    public static Outcome fly(Study study, List<StudyRun> runs, Shard shard, RecordFolder folder,
            int threads, Consumer<String> progress) throws IOException {
        long start = System.nanoTime();
        String scope = study.recordScope();
        String build = BuildId.current();
        String title = study.definition().title();
        List<StudyRun> todo = new ArrayList<>();
        int owned = 0;
        for (int i = 0; i < runs.size(); i++) {
            if (!shard.owns(i)) {
                continue;
            }
            owned++;
            StudyRun run = runs.get(i);
            Optional<RunRecord> r = folder.read(scope, run.id());
            if (r.isEmpty() || r.get().status() != RunRecord.Status.DONE
                    || !r.get().build().equals(build)) {
                todo.add(run);
            }
        }
        AtomicInteger done = new AtomicInteger();
        List<String> failed = new ArrayList<>();
        long simulatedNanos = 0;
        ExecutorService pool = Executors.newFixedThreadPool(Math.max(1, threads), r -> {
            Thread t = new Thread(r, "study-run");
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<RunRecord>> futures = new ArrayList<>();
            for (StudyRun run : todo) {
                futures.add(pool.submit(() -> {
                    RunRecord rec = flyOne(run, scope, title, build);
                    folder.write(rec);
                    synchronized (progress) {
                        progress.accept(String.format(Locale.ROOT, "  run %d of %d",
                                done.incrementAndGet(), todo.size()));
                    }
                    return rec;
                }));
            }
            for (Future<RunRecord> f : futures) {
                RunRecord rec = get(f);
                if (rec.status() == RunRecord.Status.FAILED) {
                    failed.add(rec.run() + ": " + rec.error());
                } else {
                    simulatedNanos += Math.round(rec.simulatedSeconds() * 1e9);
                }
            }
        } finally {
            pool.shutdownNow();
        }
        return new Outcome(owned, owned - todo.size(), todo.size(), failed,
                simulatedNanos / 1e9, (System.nanoTime() - start) / 1e9);
    }

    private static RunRecord flyOne(StudyRun run, String scope, String title, String build) {
        long t0 = System.nanoTime();
        try {
            Flown f = run.flight().fly();
            return RunRecord.done(scope, run.id(), title, build, f,
                    (System.nanoTime() - t0) / 1e9);
        } catch (Exception | StackOverflowError | AssertionError e) {
            // A run that throws is recorded as failed, so status names it and a rerun retries.
            return RunRecord.failed(scope, run.id(), title, build, oneLine(e),
                    (System.nanoTime() - t0) / 1e9);
        }
    }

    private static String oneLine(Throwable e) {
        return e.toString().replaceAll("\\s+", " ").trim();
    }

    private static RunRecord get(Future<RunRecord> f) throws IOException {
        try {
            return f.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof IOException io) {
                throw io;
            }
            if (e.getCause() instanceof UncheckedIOException io) {
                throw io.getCause();
            }
            throw new IllegalStateException("a run's record could not be written: "
                    + e.getCause(), e.getCause());
        }
    }
}
