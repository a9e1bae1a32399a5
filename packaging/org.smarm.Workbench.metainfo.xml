<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.smarm.Workbench</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>SMArm Workbench</name>
  <summary>Simulate, teach and tune the control of a shape-memory-alloy arm</summary>
  <description>
    <p>
      SMArm Workbench simulates a one-joint robot arm pulled by a shape-memory-alloy wire:
      the wire is heated by a voltage, cooled only by air, and its phase transformation gives
      the joint strong temperature hysteresis. It implements the adaptive controller of
      "Adaptive Control of Robotic arm with Hysteretic Joint" and shows it live.
    </p>
    <ul>
      <li>A 3D view of the arm, and live plots of angle, voltage, temperature and martensite fraction</li>
      <li>Sliders for the gains and the reference, applied while the simulation runs</li>
      <li>Hysteresis loops, figures in PNG, SVG and PDF, CSV logs, and replay</li>
      <li>A command-line tool for headless runs, sweeps and the paper's figures</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.smarm.Workbench.desktop</launchable>
  <provides>
    <binary>smarm-workbench</binary>
    <binary>smarm</binary>
  </provides>
  <categories>
    <category>Education</category>
    <category>Science</category>
  </categories>
  <url type="homepage">https://smarm-workbench.github.io/</url>
  <developer_name>The SMArm Workbench developers</developer_name>
  <screenshots>
    <screenshot type="default">
      <caption>The paper's tracking experiment at t = 150 s</caption>
      <image>https://smarm-workbench.github.io/images/workbench.png</image>
    </screenshot>
  </screenshots>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13">
      <description>
        <p>First release: the simulation core, the workbench, the command-line tool, and
        the paper's figures.</p>
      </description>
    </release>
  </releases>
</component>
