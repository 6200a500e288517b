package org.mbcap.mission;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.ByteArrayInputStream;

/**
 * Coverage-guided fuzzing of {@link QgcWplReader} (issue 7): any file gives missions or a
 * {@link MissionFormatException} naming the line and the reason, never another exception.
 * Seeds: {@code QgcWplReaderFuzzTestInputs}; {@code ./mvnw -Pfuzz} runs it as long as asked.
 */
class QgcWplReaderFuzzTest {

    @FuzzTest
    void anyFileGivesAMissionOrALineAndAReason(byte[] input) throws Exception {
        MissionReadersFuzzSupport.check(input,
                () -> QgcWplReader.read("fuzz.waypoints", new ByteArrayInputStream(input)));
    }
}
