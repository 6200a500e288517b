<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.mbcap</groupId>
    <artifactId>mbcap-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>

  <artifactId>mbcap-sim</artifactId>
  <name>mbcap-sim</name>
  <properties>
    <!-- Two test JVMs: most of these tests wait on real clocks, not on the CPU. -->
    <surefire.forkCount>2</surefire.forkCount>
  </properties>
  <description>Fast-time and real-time simulation of MBCAP fleets: virtual multicopters, channel, experiments.</description>

  <dependencies>
    <dependency>
      <groupId>org.mbcap</groupId>
      <artifactId>mbcap-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.mbcap</groupId>
      <artifactId>mbcap-uav</artifactId>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
    </dependency>
    <dependency>
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit-junit5</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
      </resource>
      <!-- The paper's scenarios and published numbers travel inside the jar, so `paper` runs
           anywhere; the repository's scenarios/ and docs/ folders stay the one source. -->
      <resource>
        <directory>${project.basedir}/../scenarios/paper</directory>
        <targetPath>org/mbcap/sim/paper/scenarios</targetPath>
        <includes>
          <include>*.json</include>
        </includes>
      </resource>
      <resource>
        <directory>${project.basedir}/../docs/paper</directory>
        <targetPath>org/mbcap/sim/paper</targetPath>
        <includes>
          <include>paper-results.json</include>
        </includes>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <executions>
          <execution>
            <phase>package</phase>
            <goals>
              <goal>shade</goal>
            </goals>
            <configuration>
              <!-- One runnable jar: java -jar mbcap-sim/target/mbcap-sim.jar -->
              <finalName>mbcap-sim</finalName>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>org.mbcap.sim.cli.Main</mainClass>
                  <manifestEntries>
                    <Implementation-Title>mbcap-sim</Implementation-Title>
                    <Implementation-Version>${project.version}</Implementation-Version>
                    <Multi-Release>true</Multi-Release>
                  </manifestEntries>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ApacheLicenseResourceTransformer"/>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ApacheNoticeResourceTransformer"/>
              </transformers>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>META-INF/MANIFEST.MF</exclude>
                    <exclude>module-info.class</exclude>
                    <exclude>META-INF/versions/*/module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- Tests that run mbcap-uav's deployment jar (*IT, e.g. the network-namespace
             end-to-end flight) run after `package`, as mbcap-uav's own do: in a reactor
             build mbcap-uav has packaged it by then. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-failsafe-plugin</artifactId>
        <version>${surefire-plugin.version}</version>
        <configuration>
          <includes>
            <include>**/*IT.java</include>
          </includes>
          <!-- Two JVMs: each IT waits on real clocks (jars flying in real time, a Slurm
               queue), and each builds its own network namespaces on a subnet and names of
               its own (TestNetwork), so two can run at once. -->
          <forkCount>2</forkCount>
          <trimStackTrace>false</trimStackTrace>
        </configuration>
        <executions>
          <execution>
            <goals>
              <goal>integration-test</goal>
              <goal>verify</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
