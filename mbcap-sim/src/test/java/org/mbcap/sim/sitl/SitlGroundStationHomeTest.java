package org.mbcap.sim.sitl;

import static org.assertj.core.api.Assertions.assertThat;

import io.dronefleet.mavlink.common.BatteryStatus;
import io.dronefleet.mavlink.common.FileTransferProtocol;
import io.dronefleet.mavlink.common.MavSeverity;
import io.dronefleet.mavlink.common.ParamRequestList;
import io.dronefleet.mavlink.common.ParamSet;
import io.dronefleet.mavlink.common.ParamValue;
import io.dronefleet.mavlink.common.RequestDataStream;
import io.dronefleet.mavlink.common.Statustext;
import io.dronefleet.mavlink.common.SysStatus;
import io.dronefleet.mavlink.minimal.Heartbeat;
import java.io.IOException;
import java.net.InetAddress;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.mbcap.runtime.Clock;

/**
 * What a ground station expects of an ArduCopter SITL (issue 22, item 5): the full parameter
 * list, unknown parameters stored, an immediate NAK to MAVLink FTP, long STATUSTEXTs chunked as
 * MAVLink2 does, BATTERY_STATUS.
 */
class SitlGroundStationHomeTest {

    private final List<String> log = new CopyOnWriteArrayList<>();
    private SitlServer server;

    private void start() throws IOException {
        start(FirmwareProfile.defaults());
    }

    /** Starts one copter of {@code firmware}, ready at once (boot scale 0). */
    private void start(FirmwareProfile firmware) throws IOException {
        server = SitlServer.start(new SitlOptions(1, List.of(HomeLocation.CMAC), 0, 1,
                InetAddress.getLoopbackAddress(), 0, log::add).withFirmware(firmware, 0),
                Clock.system());
    }

    @AfterEach
    void stop() {
        if (server != null) {
            server.close();
        }
    }

    @Test
    void theListHoldsArduCoptersCommonParametersAndAnUnknownOneIsStored() throws Exception {
        start();
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            gcs.send(ParamRequestList.builder().targetSystem(1).targetComponent(1).build());
            Map<String, ParamValue> all = new HashMap<>();
            ParamValue first = gcs.next(ParamValue.class, 2000);
            all.put(first.paramId(), first);
            int count = first.paramCount();
            while (all.size() < count) {
                ParamValue v = gcs.next(ParamValue.class, 2000);
                assertThat(v).as("PARAM_VALUE %d of %d", all.size(), count).isNotNull();
                all.put(v.paramId(), v);
            }
            assertThat(count).isGreaterThan(600);
            assertThat(all).containsKeys("ATC_RAT_PIT_P", "PSC_VELXY_P", "BATT_CAPACITY",
                    "RC1_MIN", "RC16_TRIM", "SERVO1_FUNCTION", "FLTMODE1", "FS_THR_ENABLE",
                    "SR0_EXTRA3", "COMPASS_OFS_X", "INS_ACCOFFS_X", "EK3_ENABLE", "WPNAV_SPEED");
            assertThat(all.get("ATC_RAT_PIT_D").paramValue()).isEqualTo(0.0036f);
            assertThat(all.get("SERVO1_FUNCTION").paramValue()).isEqualTo(33f);

            // A stored parameter takes the value; a fraction is not rounded away.
            gcs.send(set("ATC_RAT_PIT_D", 0.0042f));
            assertThat(gcs.next(ParamValue.class, v -> v.paramId().equals("ATC_RAT_PIT_D"),
                    2000).paramValue()).isEqualTo(0.0042f);
            // A name the copter does not know is stored at the end of the list and echoed.
            gcs.send(set("MY_OWN_PARAM", 7.5f));
            ParamValue own = gcs.next(ParamValue.class, v -> v.paramId().equals("MY_OWN_PARAM"),
                    2000);
            assertThat(own).isNotNull();
            assertThat(own.paramValue()).isEqualTo(7.5f);
            assertThat(own.paramIndex()).isEqualTo(count);
            assertThat(own.paramCount()).isEqualTo(count + 1);
            assertThat(server.copter(0).parameterValue("MY_OWN_PARAM")).isEqualTo(7.5);
        }
    }

    /** MAVProxy and QGroundControl ask for @PARAM/param.pck first: the NAK comes at once. */
    @Test
    void mavlinkFtpIsRefusedAtOnceSoTheGroundStationFallsBackToTheParameterList()
            throws Exception {
        start(FirmwareProfile.ARDUCOPTER_4);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            byte[] open = ftp(41, FtpRefusal.OPEN_FILE_RO, "@PARAM/param.pck?withdefaults=1");
            long sent = System.nanoTime();
            gcs.send(FileTransferProtocol.builder().targetNetwork(0).targetSystem(1)
                    .targetComponent(1).payload(open).build());
            FileTransferProtocol nak = gcs.next(FileTransferProtocol.class, 2000);
            double ms = (System.nanoTime() - sent) / 1e6;
            assertThat(nak).as("an FTP answer").isNotNull();
            assertThat(ms).isLessThan(500);
            byte[] p = nak.payload();
            assertThat((p[0] & 0xFF) | (p[1] & 0xFF) << 8).as("seq").isEqualTo(42);
            assertThat(p[3] & 0xFF).as("opcode").isEqualTo(FtpRefusal.NAK);
            assertThat(p[4]).as("size").isEqualTo((byte) 1);
            assertThat(p[5] & 0xFF).as("req_opcode").isEqualTo(FtpRefusal.OPEN_FILE_RO);
            assertThat(p[12]).as("error").isEqualTo((byte) FtpRefusal.ERR_FILE_NOT_FOUND);
            assertThat(nak.targetSystem()).isEqualTo(TestGcs.SYSID);
            assertThat(nak.targetComponent()).isEqualTo(TestGcs.COMPID);

            gcs.send(FileTransferProtocol.builder().targetNetwork(0).targetSystem(1)
                    .targetComponent(1).payload(ftp(43, FtpRefusal.RESET_SESSIONS, ""))
                    .build());
            FileTransferProtocol ack = gcs.next(FileTransferProtocol.class, 2000);
            assertThat(ack.payload()[3] & 0xFF).isEqualTo(FtpRefusal.ACK);
            gcs.send(ParamRequestList.builder().targetSystem(1).targetComponent(1).build());
            assertThat(gcs.next(ParamValue.class, 2000)).isNotNull();
        }
    }

    @Test
    void aLongStatusTextIsChunkedAsMavlink2Does() throws Exception {
        start(FirmwareProfile.ARDUCOPTER_4);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            gcs.send(set("WPNAV_SPEED", -100));        // refused, with a long STATUSTEXT
            List<Statustext> chunks = new ArrayList<>();
            Statustext t;
            while ((t = gcs.next(Statustext.class, s -> s.text().startsWith("WPNAV")
                    || !chunks.isEmpty(), 2000)) != null) {
                chunks.add(t);
                if (t.text().length() < StatusText.MAX_LENGTH) {
                    break;
                }
            }
            String whole = String.join("", chunks.stream().map(Statustext::text).toList());
            assertThat(whole).isEqualTo("WPNAV_SPEED -100.0 is outside what the virtual copter"
                    + " flies");
            assertThat(chunks).hasSize(2);
            assertThat(chunks.get(0).id()).isPositive().isEqualTo(chunks.get(1).id());
            assertThat(chunks).extracting(Statustext::chunkSeq).containsExactly(0, 1);
            assertThat(chunks.get(0).text()).hasSize(50);
        }
    }

    /**
     * 3.5.7 talks MAVLink1, whose STATUSTEXT has no id or chunk_seq: a long text is one cut to
     * 50 characters; and it has no FTP server (4.0 brought it), so FTP gets no answer.
     */
    @Test
    void arduCopter35CutsALongTextAndLeavesFtpUnanswered() throws Exception {
        start(FirmwareProfile.ARDUCOPTER_3_5);
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            gcs.send(set("WPNAV_SPEED", -100));
            Statustext t = gcs.next(Statustext.class, s -> s.text().startsWith("WPNAV"), 2000);
            assertThat(t).isNotNull();
            String whole = "WPNAV_SPEED -100.0 is outside what the virtual copter flies";
            assertThat(t.text()).isEqualTo(whole.substring(0, StatusText.MAX_LENGTH));
            assertThat(gcs.next(Statustext.class, s -> whole.endsWith(s.text())
                    && !s.text().isEmpty(), 700)).as("no second chunk").isNull();
            gcs.send(FileTransferProtocol.builder().targetNetwork(0).targetSystem(1)
                    .targetComponent(1).payload(ftp(41, FtpRefusal.OPEN_FILE_RO,
                            "@PARAM/param.pck?withdefaults=1")).build());
            assertThat(gcs.next(FileTransferProtocol.class, 1000)).as("no FTP on 3.5.7")
                    .isNull();
        }
    }

    @Test
    void aTextOfExactlyTwoChunksEndsWithAnEmptyOneAndAShortTextIsOneWithIdZero() {
        String hundred = "x".repeat(100);
        List<Statustext> c = StatusText.chunks(MavSeverity.MAV_SEVERITY_INFO, hundred, 9);
        assertThat(c).extracting(Statustext::chunkSeq).containsExactly(0, 1, 2);
        assertThat(c.get(2).text()).isEmpty();
        assertThat(c).extracting(Statustext::id).containsOnly(9);
        List<Statustext> one = StatusText.chunks(MavSeverity.MAV_SEVERITY_INFO, "Frame: QUAD/X",
                9);
        assertThat(one).hasSize(1);
        assertThat(one.get(0).id()).isZero();
    }

    @Test
    void batteryStatusAndSysStatusReportTheBattery() throws Exception {
        start();
        try (TestGcs gcs = new TestGcs(server.port(0))) {
            gcs.next(Heartbeat.class, 2000);
            gcs.send(RequestDataStream.builder().targetSystem(1).targetComponent(1)
                    .reqStreamId(0).reqMessageRate(4).startStop(1).build());
            BatteryStatus b = gcs.next(BatteryStatus.class, 3000);
            assertThat(b).as("BATTERY_STATUS in the streams").isNotNull();
            assertThat(b.voltages().get(0)).isEqualTo(12600);   // full, disarmed, no draw
            assertThat(b.voltages().get(1)).isEqualTo(0xFFFF);
            assertThat(b.batteryRemaining()).isEqualTo(100);
            assertThat(b.currentBattery()).isZero();
            SysStatus s = gcs.next(SysStatus.class, 3000);
            assertThat(s.voltageBattery()).isEqualTo(12600);
            assertThat(s.batteryRemaining()).isEqualTo(100);
        }
    }

    /** Twelve amperes for 60 s in the air use 200 mAh: 94 % of 3300 mAh is left. */
    @Test
    void theBatteryDrainsWhileFlying() {
        SitlBattery b = new SitlBattery();
        for (int i = 0; i < 3000; i++) {
            b.advance(0.02, true, true, 0, 3300);
        }
        SitlBattery.Reading r = b.reading(3300);
        assertThat(r.consumedMah()).isCloseTo(200, org.assertj.core.data.Offset.offset(0.1));
        assertThat(r.remaining()).isEqualTo(94);
        assertThat(r.current()).isEqualTo(SitlBattery.HOVER_AMPS);
        assertThat(r.voltage()).isLessThan(12.6).isGreaterThan(12.0);
    }

    /** What sitl --defaults does with each line of the file: the model flies the new value. */
    @Test
    void aDefaultsFileSetsTheModelsParametersAndStoresTheRest(
            @org.junit.jupiter.api.io.TempDir java.nio.file.Path dir) throws Exception {
        java.nio.file.Path parm = dir.resolve("copter.parm");
        java.nio.file.Files.writeString(parm, "WPNAV_SPEED 500\nATC_RAT_PIT_P,0.2\n"
                + "1\t1\tMY_OWN_PARAM\t3\t9\n");
        start();
        SitlCopter c = server.copter(0);
        for (Map.Entry<String, Float> e : ParameterFile.read(parm).entrySet()) {
            assertThat(c.loadParameter(e.getKey(), e.getValue())).as(e.getKey()).isEmpty();
        }
        assertThat(c.parameterValue("WPNAV_SPEED")).isEqualTo(500.0);
        assertThat(c.model().config().wpSpeed()).isEqualTo(5.0);
        assertThat(c.parameterValue("ATC_RAT_PIT_P")).isCloseTo(0.2,
                org.assertj.core.data.Offset.offset(1e-6));
        assertThat(c.parameterValue("MY_OWN_PARAM")).isEqualTo(3.0);
    }

    private static ParamSet set(String name, float value) {
        return ParamSet.builder().targetSystem(1).targetComponent(1).paramId(name)
                .paramValue(value).build();
    }

    private static byte[] ftp(int seq, int opcode, String path) {
        byte[] p = new byte[251];
        p[0] = (byte) seq;
        p[1] = (byte) (seq >> 8);
        p[3] = (byte) opcode;
        byte[] data = path.getBytes(StandardCharsets.US_ASCII);
        p[4] = (byte) data.length;
        System.arraycopy(data, 0, p, 12, data.length);
        return p;
    }
}
