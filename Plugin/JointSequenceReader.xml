<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="JointSequenceReader"
                 class="vtkJointSequenceReader"
                 label="Joint Sequence Reader">
      <Documentation
        short_help="Read a motion-capture joint table."
        long_help="Reads joint positions over time from a tab or comma separated table.">
        Reads wide joint tables (a header row "Timestamp Joint_X Joint_Y Joint_Z ...", tab
        or comma separated, optionally preceded by "key TAB value" metadata lines; a
        "LengthUnit" line gives m, cm or mm), Qualisys Track Manager TSV exports (mm), TRC
        files (empty cells are missing samples), C3D files (any processor type, integer or
        float storage; POINT:UNITS gives the unit; an invalid sample is missing), the
        reference toolbox's JSON, XLSX and MAT files, and Kinect frames (one JSON per pose,
        UTF-16; a folder of them is one recording, with the point array TrackingState), told
        apart by their content. The output
        is one point and one vertex per joint at every time step (and a line per bone for a
        known skeleton), with the point array JointName and the field data LengthUnit,
        TimeUnit and the file's metadata: every key, in order, in RecordingMetadataKeys, and
        each key's value in a string array named by the key. For a C3D, the field array
        SourceFile names the file, which a C3D written from the recording carries over.
      </Documentation>
      <!-- Repeatable, so that a numbered series opened as one in the file dialog
           (frame_0.json ... frame_11.json) comes whole: its files are the frames of one
           recording. -->
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="AddFileName"
                            clean_command="RemoveAllFileNames"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The recording to read: a joint table, a Qualisys TSV, a TRC, a C3D, the toolbox's JSON, an XLSX or a MAT file, or a folder of Kinect frames (one pose per file, named name_index.json).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ConnectSkeleton"
                         command="SetConnectSkeleton"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          When the joint names are those of a known skeleton (Kinect v2, or a subset of its
          25 joints), add a line per bone so the recording draws as a stick figure.
          Otherwise, and when off, each joint is a vertex only.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TimeUnit"
                         label="Time Unit"
                         command="SetTimeUnit"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="Seconds"/>
          <Entry value="2" text="Milliseconds"/>
          <Entry value="3" text="Microseconds"/>
          <Entry value="4" text="100 Nanoseconds"/>
        </EnumerationDomain>
        <Documentation>
          Unit of the file's timestamps. Auto: seconds where the format states them (Qualisys, TRC), else from the step between the first two poses: 1000 or more is 100 ns ticks, 1 or more milliseconds, less seconds. Time steps are seconds whatever it is.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TreatNotTrackedAsMissing"
                         label="Treat Not Tracked As Missing"
                         command="SetTreatNotTrackedAsMissing"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          For Kinect frames, whose point array TrackingState says how sure the sensor was of each joint (2 Tracked, 1 Inferred, 0 NotTracked): when on, a NotTracked sample is missing and gets corrected across. Off by default, as the reference toolbox keeps such samples.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues"
                            information_only="1"
                            repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The timestamps of the poses, in seconds.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="tsv csv txt trc c3d json xlsx mat"
                       file_description="Joint Sequence Files (tables, Qualisys TSV, TRC, C3D, JSON, Kinect frames, XLSX, MAT)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
