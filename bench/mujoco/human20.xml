<mujoco model="human20">
  <!-- Written by bench/mujoco/compare.py --regenerate from models/human.xml. -->
  <worldbody>
    <body name="pelvis" pos="0.0000 0.9800 0.0000">
      <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 0.0600 0.0000"/>
      <body name="spine" pos="0.0000 0.0600 0.0000">
        <joint name="lumbar" type="hinge" axis="1 0 0"/>
        <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 0.2400 0.0000"/>
        <body name="chest" pos="0.0000 0.2400 0.0000">
          <joint name="thoracic" type="hinge" axis="1 0 0"/>
          <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 0.1600 0.0000"/>
          <body name="neck" pos="0.0000 0.1600 0.0000">
            <joint name="cervical" type="hinge" axis="1 0 0"/>
            <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 0.1200 0.0000"/>
            <body name="head" pos="0.0000 0.1200 0.0000">
              <joint name="craniocervical" type="hinge" axis="1 0 0"/>
              <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 0.2200 0.0000"/>
            </body>
          </body>
          <body name="clavicle_l" pos="0.0000 0.1600 0.0000">
            <geom type="capsule" size="0.03" fromto="0 0 0 0.1800 -0.0200 0.0000"/>
            <body name="shoulder_l" pos="0.1800 -0.0200 0.0000">
              <joint name="shoulder_abduction_l" type="hinge" axis="1 0 0"/>
              <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.0400 0.0000"/>
              <body name="upper_arm_l" pos="0.0000 -0.0400 0.0000">
                <joint name="shoulder_flexion_l" type="hinge" axis="-1 0 0"/>
                <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.2900 0.0000"/>
                <body name="forearm_l" pos="0.0000 -0.2900 0.0000">
                  <joint name="elbow_l" type="hinge" axis="1 0 0"/>
                  <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.2560 0.0451"/>
                  <body name="hand_l" pos="0.0000 -0.2560 0.0451">
                    <joint name="wrist_l" type="hinge" axis="1 0 0"/>
                    <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.1692 0.0616"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="clavicle_r" pos="0.0000 0.1600 0.0000">
            <geom type="capsule" size="0.03" fromto="0 0 0 -0.1800 -0.0200 0.0000"/>
            <body name="shoulder_r" pos="-0.1800 -0.0200 0.0000">
              <joint name="shoulder_abduction_r" type="hinge" axis="1 0 0"/>
              <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.0400 0.0000"/>
              <body name="upper_arm_r" pos="0.0000 -0.0400 0.0000">
                <joint name="shoulder_flexion_r" type="hinge" axis="-1 0 0"/>
                <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.2900 0.0000"/>
                <body name="forearm_r" pos="0.0000 -0.2900 0.0000">
                  <joint name="elbow_r" type="hinge" axis="1 0 0"/>
                  <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.2560 0.0451"/>
                  <body name="hand_r" pos="0.0000 -0.2560 0.0451">
                    <joint name="wrist_r" type="hinge" axis="1 0 0"/>
                    <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.1692 0.0616"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="hip_l" pos="0.0000 0.0600 0.0000">
        <geom type="capsule" size="0.03" fromto="0 0 0 0.0900 -0.1000 0.0000"/>
        <body name="hip_socket_l" pos="0.0900 -0.1000 0.0000">
          <joint name="hip_abduction_l" type="hinge" axis="1 0 0"/>
          <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.0300 0.0000"/>
          <body name="thigh_l" pos="0.0000 -0.0300 0.0000">
            <joint name="hip_flexion_l" type="hinge" axis="-1 0 0"/>
            <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.4200 0.0000"/>
            <body name="shin_l" pos="0.0000 -0.4200 0.0000">
              <joint name="knee_l" type="hinge" axis="1 0 0"/>
              <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.4100 -0.0360"/>
              <body name="foot_l" pos="0.0000 -0.4100 -0.0360">
                <joint name="ankle_l" type="hinge" axis="1 0 0"/>
                <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.0600 0.1960"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="hip_r" pos="0.0000 0.0600 0.0000">
        <geom type="capsule" size="0.03" fromto="0 0 0 -0.0900 -0.1000 0.0000"/>
        <body name="hip_socket_r" pos="-0.0900 -0.1000 0.0000">
          <joint name="hip_abduction_r" type="hinge" axis="1 0 0"/>
          <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.0300 0.0000"/>
          <body name="thigh_r" pos="0.0000 -0.0300 0.0000">
            <joint name="hip_flexion_r" type="hinge" axis="-1 0 0"/>
            <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.4200 0.0000"/>
            <body name="shin_r" pos="0.0000 -0.4200 0.0000">
              <joint name="knee_r" type="hinge" axis="1 0 0"/>
              <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.4100 -0.0360"/>
              <body name="foot_r" pos="0.0000 -0.4100 -0.0360">
                <joint name="ankle_r" type="hinge" axis="1 0 0"/>
                <geom type="capsule" size="0.03" fromto="0 0 0 0.0000 -0.0600 0.1960"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
