<ServerManagerConfiguration>
  <!-- The chart the "Convergence History" port (port 1) of "ODT Mesher" and
       "ODT Mesh Optimizer" opens in: a Line Chart View whose defaults make the
       history readable at once, energy against iteration on a log axis.
       ParaView's own Line Chart View would plot every column against the row
       index on a linear axis (issue 32, item 3). Only defaults differ: every
       property of the Line Chart View and its representation is still there,
       and the history can still be shown in any other chart or spreadsheet. -->
  <ProxyGroup name="representations">
    <ChartRepresentationProxy name="ODTConvergenceChartRepresentation"
                              base_proxygroup="representations"
                              base_proxyname="XYChartRepresentation"
                              class="vtkXYChartRepresentation"
                              processes="client|dataserver|renderserver">
      <Documentation>
        The Line Chart representation of an ODT convergence history, with the
        history's Iteration column on the X axis and only its Energy series
        shown; the other columns (GradientNorm, RelativeEnergy, Seconds, ...)
        can be switched on in the Series Parameters.
      </Documentation>
      <IntVectorProperty command="SetUseIndexForXAxis"
                         override="1"
                         default_values="0"
                         name="UseIndexForXAxis"
                         number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>
          When set, the row index is used for the X axis; by default the
          history's Iteration column (XArrayName) is.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty command="SetXAxisSeriesName"
                            override="1"
                            default_values="Iteration"
                            name="XArrayName"
                            number_of_elements="1">
        <Documentation>
          The column on the X axis, used when UseIndexForXAxis is off. Default:
          Iteration.
        </Documentation>
        <ChartSeriesListDomain name="array_list" hide_partial_arrays="1">
          <RequiredProperties>
            <Property function="Input" name="Input" />
            <Property function="FieldDataSelection" name="AttributeType" />
          </RequiredProperties>
        </ChartSeriesListDomain>
        <Hints>
          <PropertyWidgetDecorator type="EnableWidgetDecorator">
            <Property name="UseIndexForXAxis" function="boolean_invert" />
          </PropertyWidgetDecorator>
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty command="SetSeriesVisibility"
                            override="1"
                            clean_command="ClearSeriesVisibilities"
                            element_types="2 0"
                            name="SeriesVisibility"
                            number_of_elements="20"
                            number_of_elements_per_command="2"
                            repeat_command="1"
                            default_values_delimiter=";"
                            default_values="Iteration;0;Round;0;Energy;1;GradientNorm;0;ConnectivityChanges;0;Accepted;0;Seconds;0;RelativeEnergy;0;RelativeGradientNorm;0;Rebuilds;0">
        <Documentation>
          The series shown, as (column, visible) pairs. Default: Energy only;
          the list names every column of the history (vtkODTMesher.h,
          "Convergence history"), whose other series can be switched on.
        </Documentation>
        <Hints>
          <SeriesEditor supports_reordering="1" />
        </Hints>
      </StringVectorProperty>
    </ChartRepresentationProxy>
  </ProxyGroup>

  <ProxyGroup name="views">
    <ContextViewProxy name="ODTConvergenceChartView"
                      base_proxygroup="views"
                      base_proxyname="XYChartView"
                      class="vtkPVXYChartView"
                      label="ODT Convergence Chart"
                      processes="client|renderserver|dataserver"
                      representation_name="ODTConvergenceChartRepresentation"
                      post_creation="SetChartTypeToLine">
      <Documentation>
        A Line Chart View for the convergence history of "ODT Mesher" and
        "ODT Mesh Optimizer": a log-scale left axis titled Energy and a bottom
        axis titled Iteration. Every Line Chart View property can be changed.
      </Documentation>
      <IntVectorProperty command="SetLeftAxisLogScale"
                         override="1"
                         default_values="1"
                         name="LeftAxisLogScale"
                         number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Log scale on the left axis. Default: on.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty command="SetLeftAxisTitle"
                         override="1"
                            name="LeftAxisTitle"
                            number_of_elements="1"
                            default_values="Energy">
        <Documentation>The left axis title. Default: Energy.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty command="SetBottomAxisTitle"
                         override="1"
                            name="BottomAxisTitle"
                            number_of_elements="1"
                            default_values="Iteration">
        <Documentation>The bottom axis title. Default: Iteration.</Documentation>
      </StringVectorProperty>
    </ContextViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
