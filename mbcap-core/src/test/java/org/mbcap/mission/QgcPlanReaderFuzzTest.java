package org.mbcap.mission;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.ByteArrayInputStream;

/**
 * Coverage-guided fuzzing of {@link QgcPlanReader} (issue 7): any file gives missions or a
 * {@link MissionFormatException} naming the line and the reason, never another exception.
 * Seeds: {@code QgcPlanReaderFuzzTestInputs}; {@code ./mvnw -Pfuzz} runs it as long as asked.
 */
class QgcPlanReaderFuzzTest {

    @FuzzTest
    void anyFileGivesAMissionOrALineAndAReason(byte[] input) throws Exception {
        MissionReadersFuzzSupport.check(input,
                () -> QgcPlanReader.read("fuzz.plan", new ByteArrayInputStream(input)));
    }
}
