package org.mbcap.sim.study;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** {@code --shard K/N}: what parses, what is refused and why, and who owns which run. */
class ShardTest {

    @ParameterizedTest
    @CsvSource({"0/1, 0, 1", "3/4, 3, 4", " 2 / 8 , 2, 8"})
    void parsesKOverN(String text, int k, int n) {
        assertThat(Shard.parse(text)).isEqualTo(new Shard(k, n));
    }

    @ParameterizedTest
    @CsvSource(delimiter = ';', value = {"4/4; 0 <= K < N", "1/0; N >= 1", "-1/4; 0 <= K < N",
        "1; K/N (e.g. 0/4)", "a/4; whole numbers", "1/2/3; K/N (e.g. 0/4)"})
    void refusesWhatIsNoShard(String text, String says) {
        assertThatThrownBy(() -> Shard.parse(text)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining(says).hasMessageContaining(text);
    }

    @Test
    void theShardsOfAStudyTakeEveryRunOnceIndexModuloN() {
        List<List<Integer>> owned = new ArrayList<>();
        for (int k = 0; k < 3; k++) {
            List<Integer> mine = new ArrayList<>();
            for (int i = 0; i < 8; i++) {
                if (new Shard(k, 3).owns(i)) {
                    mine.add(i);
                }
            }
            owned.add(mine);
        }
        assertThat(owned).containsExactly(List.of(0, 3, 6), List.of(1, 4, 7), List.of(2, 5));
        assertThat(Shard.ALL.owns(7)).isTrue();
    }
}
