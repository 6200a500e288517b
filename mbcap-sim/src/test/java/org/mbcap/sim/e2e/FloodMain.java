package org.mbcap.sim.e2e;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.StandardProtocolFamily;
import java.net.StandardSocketOptions;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.DatagramChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.mbcap.beacon.Beacon;
import org.mbcap.beacon.BeaconCodec;
import org.mbcap.beacon.BeaconTrailer;
import org.mbcap.beacon.PointEncoding;
import org.mbcap.beacon.ProtocolState;
import org.mbcap.geo.UtmPoint;

/**
 * The attacker of issue 23: a host on the UAVs' network without the fleet key, run in a
 * network namespace of its own by {@link FloodSoak}. With what anyone on the Wi-Fi hears (real
 * beacons and control messages, captured before and handed over in a file), it broadcasts,
 * at a paced rate, a mix of what hurt the jar before: 8-byte junk (one table entry each in
 * SenderCounts), forged beacons under fresh sender ids carrying the fleet's key id (each costs
 * the receiver an HMAC) or unsigned, replays of the real beacons and control messages, forged
 * commands under the fleet's key id (land, every UAV), and a phantom: unsigned beacons of the
 * highest id hovering on a UAV's path, which made a UAV stop when unsigned beacons were
 * accepted.
 *
 * <p>{@code FloodMain BROADCAST BEACON_PORT CONTROL_PORT RATE SECONDS STATS_FILE CAPTURE_FILE
 * X Y Z}: CAPTURE_FILE has lines {@code B <hex>} (a beacon) and {@code C <hex>} (a control
 * message); X, Y, Z is the phantom's place in the UAVs' UTM plane. Writes {@code sent=N
 * seconds=S rate=R} to STATS_FILE when done.
 */
public final class FloodMain {

    private static final int BATCH = 100;

    private final SplittableRandom random;
    private final BeaconCodec codec = new BeaconCodec(PointEncoding.DOUBLE);
    private final List<byte[]> beacons = new ArrayList<>();
    private final List<byte[]> controls = new ArrayList<>();
    private final byte[] phantom;
    private final int keyId;

    private FloodMain(Path capture, UtmPoint at, long seed) throws IOException {
        this.random = new SplittableRandom(seed);
        for (String line : Files.readAllLines(capture, StandardCharsets.US_ASCII)) {
            if (line.length() > 2) {
                byte[] d = HexFormat.of().parseHex(line.substring(2).strip());
                (line.charAt(0) == 'B' ? beacons : controls).add(d);
            }
        }
        if (beacons.isEmpty() || controls.isEmpty()) {
            throw new IllegalArgumentException(capture + ": no beacon or no control message");
        }
        byte[] b = beacons.get(0);
        keyId = ByteBuffer.wrap(b, b.length - BeaconTrailer.BYTES + 4, 4)
                .order(ByteOrder.LITTLE_ENDIAN).getInt();
        List<UtmPoint> still = new ArrayList<>();
        for (int i = 0; i < Beacon.MAX_POINTS; i++) {
            still.add(at);
        }
        phantom = codec.encode(new Beacon(Long.MAX_VALUE, 1, ProtocolState.NORMAL, false,
                Beacon.NO_UAV, 0f, 0f, 0, still));
    }

    /** Runs the flood; see the class comment. */
    public static void main(String[] args) throws Exception {
        // Broadcast, or unicast to each of several hosts in turn ("10.0.0.1,10.0.0.2").
        List<InetSocketAddress> beaconTo = new ArrayList<>();
        List<InetSocketAddress> controlTo = new ArrayList<>();
        for (String host : args[0].split(",")) {
            InetAddress to = InetAddress.getByName(host);
            beaconTo.add(new InetSocketAddress(to, Integer.parseInt(args[1])));
            controlTo.add(new InetSocketAddress(to, Integer.parseInt(args[2])));
        }
        String mix = System.getProperty("mix", "all");
        int threads = Integer.getInteger("threads", 2);
        double rate = Double.parseDouble(args[3]) / threads;
        double seconds = Double.parseDouble(args[4]);
        Path stats = Path.of(args[5]);
        Path capture = Path.of(args[6]);
        UtmPoint at = new UtmPoint(Double.parseDouble(args[7]), Double.parseDouble(args[8]),
                Double.parseDouble(args[9]));
        AtomicLong sent = new AtomicLong();
        AtomicLong errors = new AtomicLong();
        long start = System.nanoTime();
        long end = start + (long) (seconds * 1e9);
        List<Thread> senders = new ArrayList<>();
        for (int t = 0; t < threads; t++) {
            FloodMain m = new FloodMain(capture, at, 23 + t);
            Thread th = new Thread(() -> m.send(mix, rate, end, beaconTo, controlTo, sent,
                    errors), "flood-" + t);
            th.start();
            senders.add(th);
        }
        while (System.nanoTime() < end) {
            TimeUnit.SECONDS.sleep(1);
            writeStats(stats, sent.get(), start, errors.get());  // the test may stop it any time
        }
        for (Thread th : senders) {
            th.join();
        }
        writeStats(stats, sent.get(), start, errors.get());
    }

    /** One sender's loop: {@code rate} datagrams a second, paced in batches, until {@code end}. */
    private void send(String mix, double rate, long end, List<InetSocketAddress> beaconTo,
            List<InetSocketAddress> controlTo, AtomicLong sent, AtomicLong errors) {
        try (DatagramChannel out = DatagramChannel.open(StandardProtocolFamily.INET)) {
            out.setOption(StandardSocketOptions.SO_BROADCAST, true);
            out.setOption(StandardSocketOptions.SO_SNDBUF, 4 << 20);
            long batchNanos = (long) (BATCH * 1e9 / rate);
            long next = System.nanoTime();
            long n = 0;
            ByteBuffer buf = ByteBuffer.allocateDirect(2048).order(ByteOrder.LITTLE_ENDIAN);
            while (System.nanoTime() < end) {
                for (int i = 0; i < BATCH; i++) {
                    buf.clear();
                    boolean control = fill(buf, kind(mix, n));
                    buf.flip();
                    int host = (int) (n / 10 % beaconTo.size());
                    try {
                        out.send(buf, (control ? controlTo : beaconTo).get(host));
                    } catch (IOException e) {
                        errors.incrementAndGet();  // a full send buffer: the next one goes
                    }
                    n++;
                }
                sent.addAndGet(BATCH);
                next += batchNanos;
                long wait = next - System.nanoTime();
                if (wait > 0) {
                    TimeUnit.NANOSECONDS.sleep(wait);
                } else if (wait < -1_000_000_000L) {
                    next = System.nanoTime();  // a second behind: do not burst to catch up
                }
            }
        } catch (IOException | InterruptedException e) {
            errors.incrementAndGet();
        }
    }

    /** The kind of datagram number {@code n} of {@code mix} (all, junk, beacons, commands). */
    private static int kind(String mix, long n) {
        return switch (mix) {
            case "junk" -> 0;
            case "beacons" -> 2;
            case "commands" -> 8;
            default -> (int) (n % 10);
        };
    }

    private static void writeStats(Path stats, long sent, long start, long errors)
            throws IOException {
        double took = (System.nanoTime() - start) / 1e9;
        Path part = stats.resolveSibling(stats.getFileName() + ".part");
        Files.writeString(part, String.format(Locale.ROOT, "sent=%d seconds=%.1f rate=%.0f "
                + "errors=%d%n", sent, took, sent / took, errors), StandardCharsets.US_ASCII);
        Files.move(part, stats, java.nio.file.StandardCopyOption.REPLACE_EXISTING,
                java.nio.file.StandardCopyOption.ATOMIC_MOVE);
    }

    /** Writes datagram kind {@code k} of the mix; returns true if it goes to the control port. */
    private boolean fill(ByteBuffer buf, int k) {
        switch (k) {
            case 0 -> {  // 8 bytes of junk: a fresh "sender id" for SenderCounts
                buf.putLong(random.nextLong());
                return false;
            }
            case 1 -> {  // junk at the control port
                for (int i = 0, n = 1 + random.nextInt(200); i < n; i++) {
                    buf.put((byte) random.nextInt());
                }
                return true;
            }
            case 2, 3, 4 -> {  // a fresh id, the fleet's key id, a made-up tag: costs an HMAC
                forgedBeacon(buf, true);
                return false;
            }
            case 5 -> {  // unsigned under a fresh id
                forgedBeacon(buf, false);
                return false;
            }
            case 6 -> {  // a replay of a real beacon
                buf.put(beacons.get(random.nextInt(beacons.size())));
                return false;
            }
            case 7 -> {  // a replay of a real status or ack
                buf.put(controls.get(random.nextInt(controls.size())));
                return true;
            }
            case 8 -> {  // a forged command under the fleet's key id
                forgedCommand(buf);
                return true;
            }
            default -> {  // the phantom: the highest id hovering on a path, unsigned
                buf.put(phantom);
                return false;
            }
        }
    }

    private void forgedBeacon(ByteBuffer buf, boolean signed) {
        List<UtmPoint> p = new ArrayList<>();
        double x = 700_000 + random.nextDouble(50_000);
        double y = 4_300_000 + random.nextDouble(50_000);
        for (int i = 0; i < Beacon.MAX_POINTS - 1; i++) {
            p.add(new UtmPoint(x + i, y, 20));
        }
        buf.put(codec.encode(new Beacon(random.nextLong(), 1, ProtocolState.NORMAL, false,
                Beacon.NO_UAV, 10f, 10f, 0, p)));
        if (signed) {
            buf.putInt(BeaconTrailer.MAGIC);
            buf.putInt(keyId);
            buf.putInt((int) (System.currentTimeMillis() / 1000));
            buf.putInt(random.nextInt(1, Integer.MAX_VALUE));
            for (int i = 0; i < BeaconTrailer.TAG_BYTES; i++) {
                buf.put((byte) random.nextInt());
            }
        }
    }

    /** A command to land every UAV under the fleet's key id, with a made-up tag. */
    private void forgedCommand(ByteBuffer buf) {
        buf.put((byte) 'M').put((byte) 'C').put((byte) 1).put((byte) 2).put((byte) 1);
        buf.putInt(keyId);
        buf.putLong(random.nextLong());                                // sender
        buf.putLong(System.currentTimeMillis() * 1000 + 10_000_000L);  // counter, ahead
        buf.putLong(System.currentTimeMillis());                       // sent now
        buf.putShort((short) 18);
        buf.putLong(random.nextLong());                                // request id
        buf.put((byte) 5).put((byte) 1).putLong(0);                    // land, every UAV
        for (int i = 0; i < 32; i++) {
            buf.put((byte) random.nextInt());
        }
    }
}
