<?xml version='1.0' encoding='utf-8'?>
<testsuites tests="1810" failures="0" errors="0" skipped="0">
  <testsuite name="ocp-verify" tests="1810" failures="0" errors="0" skipped="0">
    <properties>
      <property name="revision" value="95709ce924d1" />
      <property name="versions" value="python=3.11.7 numpy=2.4.6 scipy=1.17.1 numba=0.68.1 casadi=3.8.2 cvxpy=1.9.3 clarabel=0.11.1" />
      <property name="machine" value="x86_64 Linux cores=2" />
      <property name="suite" value="default" />
      <property name="seed" value="0" />
      <property name="families" value="(all)" />
      <property name="audited" value="ipopt" />
      <property name="reference" value="ipopt" />
      <property name="config" value="(defaults)" />
      <property name="config_fingerprint" value="70164e28c7800c2a" />
    </properties>
    <testcase classname="paper.fig1" name="consistency[ipopt]" time="0.004278">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="kkt_paper[ipopt]" time="0.004278">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="kkt_ipopt[ipopt]" time="0.003555">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="second_order[ipopt]" time="0.004278">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="reference_agreement[ipopt+fatrop]" time="0.001761">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="best_known[best_known]" time="0.024814">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="consistency[ipopt]" time="0.003833">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="kkt_paper[ipopt]" time="0.003833">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="kkt_ipopt[ipopt]" time="0.003399">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="second_order[ipopt]" time="0.003833">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="reference_agreement[ipopt+fatrop]" time="0.001428">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="best_known[best_known]" time="0.058377">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="consistency[ipopt]" time="0.007239">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="kkt_paper[ipopt]" time="0.007239">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="kkt_ipopt[ipopt]" time="0.005644">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="second_order[ipopt]" time="0.007239">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="reference_agreement[ipopt+fatrop]" time="0.003318">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="best_known[best_known]" time="0.094516">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="consistency[ipopt]" time="0.008894">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="kkt_paper[ipopt]" time="0.008894">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="kkt_ipopt[ipopt]" time="0.005644">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="second_order[ipopt]" time="0.008894">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="reference_agreement[ipopt+fatrop]" time="0.001592">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="best_known[best_known]" time="0.002365">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="consistency[ipopt]" time="0.006701">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="kkt_paper[ipopt]" time="0.006701">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="kkt_ipopt[ipopt]" time="0.006288">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="second_order[ipopt]" time="0.006701">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="reference_agreement[ipopt+fatrop]" time="0.001860">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="best_known[best_known]" time="0.001837">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="consistency[ipopt]" time="0.010370">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="kkt_paper[ipopt]" time="0.010370">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="kkt_ipopt[ipopt]" time="0.006465">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="second_order[ipopt]" time="0.010370">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="reference_agreement[ipopt+fatrop]" time="0.001701">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="best_known[best_known]" time="0.002129">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="consistency[ipopt]" time="0.005508">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="kkt_paper[ipopt]" time="0.005508">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="kkt_ipopt[ipopt]" time="0.002498">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="second_order[ipopt]" time="0.005508">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="reference_agreement[ipopt+fatrop]" time="0.001341">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="best_known[best_known]" time="0.002012">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="consistency[ipopt]" time="0.002114">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="kkt_paper[ipopt]" time="0.002114">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="kkt_ipopt[ipopt]" time="0.002105">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="second_order[ipopt]" time="0.002114">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="reference_agreement[ipopt+fatrop]" time="0.001004">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="best_known[best_known]" time="0.002240">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="consistency[ipopt]" time="0.003696">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="kkt_paper[ipopt]" time="0.003696">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="kkt_ipopt[ipopt]" time="0.003599">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="second_order[ipopt]" time="0.003696">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="reference_agreement[ipopt+fatrop]" time="0.001935">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="best_known[best_known]" time="0.002531">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="consistency[ipopt]" time="0.006922">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="kkt_paper[ipopt]" time="0.006402">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="kkt_ipopt[ipopt]" time="0.006922">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="second_order[ipopt]" time="0.006922">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="reference_agreement[ipopt+fatrop]" time="0.002596">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="best_known[best_known]" time="0.020594">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="consistency[ipopt]" time="0.004109">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="kkt_paper[ipopt]" time="0.004109">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="kkt_ipopt[ipopt]" time="0.003848">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="second_order[ipopt]" time="0.004109">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="reference_agreement[ipopt+fatrop]" time="0.001572">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="best_known[best_known]" time="0.022044">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="consistency[ipopt]" time="0.004684">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="kkt_paper[ipopt]" time="0.004684">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="kkt_ipopt[ipopt]" time="0.004501">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="second_order[ipopt]" time="0.004684">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="reference_agreement[ipopt+fatrop]" time="0.002038">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="best_known[best_known]" time="0.049077">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="consistency[ipopt]" time="0.004761">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="kkt_paper[ipopt]" time="0.004761">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="kkt_ipopt[ipopt]" time="0.004176">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="second_order[ipopt]" time="0.004761">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="reference_agreement[ipopt+fatrop]" time="0.001665">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="best_known[best_known]" time="0.096949">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="consistency[ipopt]" time="0.004541">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="kkt_paper[ipopt]" time="0.004515">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="kkt_ipopt[ipopt]" time="0.004541">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="second_order[ipopt]" time="0.004541">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="reference_agreement[ipopt+fatrop]" time="0.001942">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="best_known[best_known]" time="0.216603">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="consistency[ipopt]" time="0.001908">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="kkt_paper[ipopt]" time="0.001908">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="kkt_ipopt[ipopt]" time="0.001500">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="second_order[ipopt]" time="0.001908">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="reference_agreement[ipopt+fatrop]" time="0.000608">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="global_convex[ipopt]" time="0.001908">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="best_known[best_known]" time="0.001429">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="consistency[ipopt]" time="0.004400">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="kkt_paper[ipopt]" time="0.004400">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="kkt_ipopt[ipopt]" time="0.004279">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="second_order[ipopt]" time="0.004400">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="reference_agreement[ipopt+fatrop]" time="0.001734">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="global_convex[ipopt]" time="0.004400">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="best_known[best_known]" time="0.001496">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="consistency[ipopt]" time="0.003542">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="kkt_paper[ipopt]" time="0.003542">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="kkt_ipopt[ipopt]" time="0.002802">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="second_order[ipopt]" time="0.003542">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="reference_agreement[ipopt+fatrop]" time="0.001681">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="global_convex[ipopt]" time="0.003542">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="best_known[best_known]" time="0.001512">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="consistency[ipopt]" time="0.003047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="kkt_paper[ipopt]" time="0.003047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="kkt_ipopt[ipopt]" time="0.002631">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="second_order[ipopt]" time="0.003047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="reference_agreement[ipopt+fatrop]" time="0.000958">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="global_convex[ipopt]" time="0.003047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="best_known[best_known]" time="0.001710">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="consistency[ipopt]" time="0.001945">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="kkt_paper[ipopt]" time="0.001945">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="kkt_ipopt[ipopt]" time="0.001872">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="second_order[ipopt]" time="0.001945">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="reference_agreement[ipopt+fatrop]" time="0.001176">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="global_convex[ipopt]" time="0.001945">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="best_known[best_known]" time="0.001551">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="consistency[ipopt]" time="0.002539">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="kkt_paper[ipopt]" time="0.002539">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="kkt_ipopt[ipopt]" time="0.002364">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="second_order[ipopt]" time="0.002539">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="reference_agreement[ipopt+fatrop]" time="0.001365">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="global_convex[ipopt]" time="0.002539">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="best_known[best_known]" time="0.002638">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="consistency[ipopt]" time="0.002133">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="kkt_paper[ipopt]" time="0.002133">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="kkt_ipopt[ipopt]" time="0.001870">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="second_order[ipopt]" time="0.002133">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="reference_agreement[ipopt+fatrop]" time="0.000711">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="global_convex[ipopt]" time="0.002133">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="best_known[best_known]" time="0.001735">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="consistency[ipopt]" time="0.004250">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="kkt_paper[ipopt]" time="0.004250">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="kkt_ipopt[ipopt]" time="0.003672">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="second_order[ipopt]" time="0.004250">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="reference_agreement[ipopt+fatrop]" time="0.002123">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="global_convex[ipopt]" time="0.004250">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="best_known[best_known]" time="0.001210">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="consistency[ipopt]" time="0.001722">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="kkt_paper[ipopt]" time="0.001722">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="kkt_ipopt[ipopt]" time="0.001667">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="second_order[ipopt]" time="0.001722">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="reference_agreement[ipopt+fatrop]" time="0.000877">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="global_convex[ipopt]" time="0.001722">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="best_known[best_known]" time="0.001095">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="consistency[ipopt]" time="0.002594">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="kkt_paper[ipopt]" time="0.002594">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="kkt_ipopt[ipopt]" time="0.002292">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="second_order[ipopt]" time="0.002594">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="reference_agreement[ipopt+fatrop]" time="0.000849">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="global_convex[ipopt]" time="0.002594">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="best_known[best_known]" time="0.001837">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="consistency[ipopt]" time="0.001775">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="kkt_paper[ipopt]" time="0.001775">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="kkt_ipopt[ipopt]" time="0.001750">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="second_order[ipopt]" time="0.001775">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="reference_agreement[ipopt+fatrop]" time="0.001215">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="global_convex[ipopt]" time="0.001775">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="best_known[best_known]" time="0.001378">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="consistency[ipopt]" time="0.002722">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="kkt_paper[ipopt]" time="0.002722">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="kkt_ipopt[ipopt]" time="0.002462">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="second_order[ipopt]" time="0.002722">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="reference_agreement[ipopt+fatrop]" time="0.000881">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="global_convex[ipopt]" time="0.002722">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="best_known[best_known]" time="0.001515">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="consistency[ipopt]" time="0.001949">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="kkt_paper[ipopt]" time="0.001949">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="kkt_ipopt[ipopt]" time="0.001656">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="second_order[ipopt]" time="0.001949">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="reference_agreement[ipopt+fatrop]" time="0.001115">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="global_convex[ipopt]" time="0.001949">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="best_known[best_known]" time="0.001397">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="consistency[ipopt]" time="0.002413">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="kkt_paper[ipopt]" time="0.002318">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="kkt_ipopt[ipopt]" time="0.002413">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="second_order[ipopt]" time="0.002413">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="reference_agreement[ipopt+fatrop]" time="0.001435">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="global_convex[ipopt]" time="0.002413">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="best_known[best_known]" time="0.002304">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="consistency[ipopt]" time="0.002694">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="kkt_paper[ipopt]" time="0.002694">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="kkt_ipopt[ipopt]" time="0.002384">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="second_order[ipopt]" time="0.002694">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="reference_agreement[ipopt+fatrop]" time="0.001467">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="global_convex[ipopt]" time="0.002694">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="best_known[best_known]" time="0.001525">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="consistency[ipopt]" time="0.002770">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="kkt_paper[ipopt]" time="0.002770">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="kkt_ipopt[ipopt]" time="0.002465">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="second_order[ipopt]" time="0.002770">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="reference_agreement[ipopt+fatrop]" time="0.001245">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="global_convex[ipopt]" time="0.002770">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="best_known[best_known]" time="0.001797">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="consistency[ipopt]" time="0.002012">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="kkt_paper[ipopt]" time="0.002012">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="kkt_ipopt[ipopt]" time="0.001484">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="second_order[ipopt]" time="0.002012">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="reference_agreement[ipopt+fatrop]" time="0.000577">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="global_convex[ipopt]" time="0.002012">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="best_known[best_known]" time="0.001123">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="consistency[ipopt]" time="0.002353">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="kkt_paper[ipopt]" time="0.002353">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="kkt_ipopt[ipopt]" time="0.002043">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="second_order[ipopt]" time="0.002353">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="reference_agreement[ipopt+fatrop]" time="0.000741">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="global_convex[ipopt]" time="0.002353">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="best_known[best_known]" time="0.001386">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="consistency[ipopt]" time="0.001844">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="kkt_paper[ipopt]" time="0.001763">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="kkt_ipopt[ipopt]" time="0.001844">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="second_order[ipopt]" time="0.001844">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="reference_agreement[ipopt+fatrop]" time="0.000622">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="global_convex[ipopt]" time="0.001844">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="best_known[best_known]" time="0.001377">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="consistency[ipopt]" time="0.002542">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="kkt_paper[ipopt]" time="0.002318">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="kkt_ipopt[ipopt]" time="0.002542">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="second_order[ipopt]" time="0.002542">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="reference_agreement[ipopt+fatrop]" time="0.000888">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="global_convex[ipopt]" time="0.002542">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="best_known[best_known]" time="0.001847">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="consistency[ipopt]" time="0.001924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="kkt_paper[ipopt]" time="0.001924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="kkt_ipopt[ipopt]" time="0.001893">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="second_order[ipopt]" time="0.001924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="reference_agreement[ipopt+fatrop]" time="0.000710">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="global_convex[ipopt]" time="0.001924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="best_known[best_known]" time="0.001804">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="consistency[ipopt]" time="0.002698">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="kkt_paper[ipopt]" time="0.002698">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="kkt_ipopt[ipopt]" time="0.002516">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="second_order[ipopt]" time="0.002698">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="reference_agreement[ipopt+fatrop]" time="0.000952">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="global_convex[ipopt]" time="0.002698">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="best_known[best_known]" time="0.002269">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="consistency[ipopt]" time="0.002095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="kkt_paper[ipopt]" time="0.002095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="kkt_ipopt[ipopt]" time="0.001865">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="second_order[ipopt]" time="0.002095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="reference_agreement[ipopt+fatrop]" time="0.000954">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="global_convex[ipopt]" time="0.002095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="best_known[best_known]" time="0.001681">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="consistency[ipopt]" time="0.004687">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="kkt_paper[ipopt]" time="0.004687">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="kkt_ipopt[ipopt]" time="0.004151">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="second_order[ipopt]" time="0.004687">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="reference_agreement[ipopt+fatrop]" time="0.002451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="global_convex[ipopt]" time="0.004687">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="best_known[best_known]" time="0.002206">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="consistency[ipopt]" time="0.003967">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="kkt_paper[ipopt]" time="0.003967">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="kkt_ipopt[ipopt]" time="0.003405">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="second_order[ipopt]" time="0.003967">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="reference_agreement[ipopt+fatrop]" time="0.001193">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="best_known[best_known]" time="0.010178">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="consistency[ipopt]" time="0.002988">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="kkt_paper[ipopt]" time="0.002988">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="kkt_ipopt[ipopt]" time="0.002727">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="second_order[ipopt]" time="0.002988">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="reference_agreement[ipopt+fatrop]" time="0.001200">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="best_known[best_known]" time="0.018672">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="consistency[ipopt]" time="0.003967">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="kkt_paper[ipopt]" time="0.003967">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="kkt_ipopt[ipopt]" time="0.003759">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="second_order[ipopt]" time="0.003967">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="reference_agreement[ipopt+fatrop]" time="0.001648">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="best_known[best_known]" time="0.014829">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="consistency[ipopt]" time="0.003522">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="kkt_paper[ipopt]" time="0.003522">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="kkt_ipopt[ipopt]" time="0.003051">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="second_order[ipopt]" time="0.003522">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="reference_agreement[ipopt+fatrop]" time="0.001741">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="best_known[best_known]" time="0.027746">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="consistency[ipopt]" time="0.003542">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="kkt_paper[ipopt]" time="0.003542">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="kkt_ipopt[ipopt]" time="0.003193">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="second_order[ipopt]" time="0.003542">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="reference_agreement[ipopt+fatrop]" time="0.001312">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="best_known[best_known]" time="0.025800">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="consistency[ipopt]" time="0.002431">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="kkt_paper[ipopt]" time="0.002212">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="kkt_ipopt[ipopt]" time="0.002431">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="second_order[ipopt]" time="0.002431">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="reference_agreement[ipopt+fatrop]" time="0.001173">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="best_known[best_known]" time="0.001684">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="consistency[ipopt]" time="0.003395">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="kkt_paper[ipopt]" time="0.003395">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="kkt_ipopt[ipopt]" time="0.003373">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="second_order[ipopt]" time="0.003395">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="reference_agreement[ipopt+fatrop]" time="0.001236">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="best_known[best_known]" time="0.014610">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="consistency[ipopt]" time="0.002942">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="kkt_paper[ipopt]" time="0.002942">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="kkt_ipopt[ipopt]" time="0.002631">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="second_order[ipopt]" time="0.002942">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="reference_agreement[ipopt+fatrop]" time="0.001046">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="best_known[best_known]" time="0.013483">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="consistency[ipopt]" time="0.003267">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="kkt_paper[ipopt]" time="0.003267">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="kkt_ipopt[ipopt]" time="0.002715">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="second_order[ipopt]" time="0.003267">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="reference_agreement[ipopt+fatrop]" time="0.001573">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="best_known[best_known]" time="0.013633">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="consistency[ipopt]" time="0.002198">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="kkt_paper[ipopt]" time="0.002198">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="kkt_ipopt[ipopt]" time="0.002087">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="second_order[ipopt]" time="0.002198">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="reference_agreement[ipopt+fatrop]" time="0.000940">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="best_known[best_known]" time="0.012687">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="consistency[ipopt]" time="0.002547">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="kkt_paper[ipopt]" time="0.002472">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="kkt_ipopt[ipopt]" time="0.002547">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="second_order[ipopt]" time="0.002547">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="reference_agreement[ipopt+fatrop]" time="0.000845">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="best_known[best_known]" time="0.001498">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="consistency[ipopt]" time="0.002665">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="kkt_paper[ipopt]" time="0.002384">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="kkt_ipopt[ipopt]" time="0.002665">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="second_order[ipopt]" time="0.002665">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="reference_agreement[ipopt+fatrop]" time="0.001379">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="best_known[best_known]" time="0.001999">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="consistency[ipopt]" time="0.001954">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="kkt_paper[ipopt]" time="0.001954">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="kkt_ipopt[ipopt]" time="0.001829">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="second_order[ipopt]" time="0.001954">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="reference_agreement[ipopt+fatrop]" time="0.000850">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="best_known[best_known]" time="0.001773">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="consistency[ipopt]" time="0.002699">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="kkt_paper[ipopt]" time="0.002699">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="kkt_ipopt[ipopt]" time="0.002518">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="second_order[ipopt]" time="0.002699">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="reference_agreement[ipopt+fatrop]" time="0.000970">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="best_known[best_known]" time="0.042993">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="consistency[ipopt]" time="0.008605">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="kkt_paper[ipopt]" time="0.008605">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="kkt_ipopt[ipopt]" time="0.003050">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="second_order[ipopt]" time="0.008605">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="reference_agreement[ipopt+fatrop]" time="0.001909">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="best_known[best_known]" time="0.025878">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="consistency[ipopt]" time="0.001983">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="kkt_paper[ipopt]" time="0.001983">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="kkt_ipopt[ipopt]" time="0.001885">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="second_order[ipopt]" time="0.001983">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="reference_agreement[ipopt+fatrop]" time="0.000996">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="best_known[best_known]" time="0.001575">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="consistency[ipopt]" time="0.002741">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="kkt_paper[ipopt]" time="0.002741">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="kkt_ipopt[ipopt]" time="0.002483">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="second_order[ipopt]" time="0.002741">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="reference_agreement[ipopt+fatrop]" time="0.001405">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="best_known[best_known]" time="0.012182">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="consistency[ipopt]" time="0.002254">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="kkt_paper[ipopt]" time="0.002254">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="kkt_ipopt[ipopt]" time="0.002016">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="second_order[ipopt]" time="0.002254">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="reference_agreement[ipopt+fatrop]" time="0.001146">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="best_known[best_known]" time="0.001998">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="consistency[ipopt]" time="0.002536">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="kkt_paper[ipopt]" time="0.002536">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="kkt_ipopt[ipopt]" time="0.002374">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="second_order[ipopt]" time="0.002536">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="reference_agreement[ipopt+fatrop]" time="0.001271">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="best_known[best_known]" time="0.013391">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="consistency[ipopt]" time="0.012733">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="kkt_paper[ipopt]" time="0.012733">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="kkt_ipopt[ipopt]" time="0.010893">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="second_order[ipopt]" time="0.012733">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="reference_agreement[ipopt+fatrop]" time="0.004827">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="best_known[best_known]" time="0.163170">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="consistency[ipopt]" time="0.002311">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="kkt_paper[ipopt]" time="0.002243">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="kkt_ipopt[ipopt]" time="0.002311">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="second_order[ipopt]" time="0.002311">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="reference_agreement[ipopt+fatrop]" time="0.000865">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="best_known[best_known]" time="0.001609">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="consistency[ipopt]" time="0.002060">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="kkt_paper[ipopt]" time="0.002060">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="kkt_ipopt[ipopt]" time="0.001883">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="second_order[ipopt]" time="0.002060">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="reference_agreement[ipopt+fatrop]" time="0.000843">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="best_known[best_known]" time="0.001699">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="consistency[ipopt]" time="0.010437">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="kkt_paper[ipopt]" time="0.009356">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="kkt_ipopt[ipopt]" time="0.010437">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="second_order[ipopt]" time="0.010437">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="reference_agreement[ipopt+fatrop]" time="0.009842">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="best_known[best_known]" time="0.057846">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="consistency[ipopt]" time="0.002306">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="kkt_paper[ipopt]" time="0.002306">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="kkt_ipopt[ipopt]" time="0.001882">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="second_order[ipopt]" time="0.002306">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="reference_agreement[ipopt+fatrop]" time="0.001214">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="best_known[best_known]" time="0.001955">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="consistency[ipopt]" time="0.003315">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="kkt_paper[ipopt]" time="0.003261">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="kkt_ipopt[ipopt]" time="0.003315">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="second_order[ipopt]" time="0.003315">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="reference_agreement[ipopt+fatrop]" time="0.001512">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="best_known[best_known]" time="0.011667">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="consistency[ipopt]" time="0.003112">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="kkt_paper[ipopt]" time="0.003103">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="kkt_ipopt[ipopt]" time="0.003112">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="second_order[ipopt]" time="0.003112">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="reference_agreement[ipopt+fatrop]" time="0.001099">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="best_known[best_known]" time="0.011483">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="consistency[ipopt]" time="0.002805">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="kkt_paper[ipopt]" time="0.002805">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="kkt_ipopt[ipopt]" time="0.002536">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="second_order[ipopt]" time="0.002805">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="reference_agreement[ipopt+fatrop]" time="0.001356">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="best_known[best_known]" time="0.013537">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="consistency[ipopt]" time="0.002528">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="kkt_paper[ipopt]" time="0.002449">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="kkt_ipopt[ipopt]" time="0.002528">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="second_order[ipopt]" time="0.002528">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="reference_agreement[ipopt+fatrop]" time="0.001484">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="best_known[best_known]" time="0.023467">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="consistency[ipopt]" time="0.002924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="kkt_paper[ipopt]" time="0.002924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="kkt_ipopt[ipopt]" time="0.002850">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="second_order[ipopt]" time="0.002924">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="reference_agreement[ipopt+fatrop]" time="0.001684">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="best_known[best_known]" time="0.026084">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="consistency[ipopt]" time="0.002075">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="kkt_paper[ipopt]" time="0.002075">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="kkt_ipopt[ipopt]" time="0.002019">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="second_order[ipopt]" time="0.002075">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="reference_agreement[ipopt+fatrop]" time="0.001052">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="best_known[best_known]" time="0.001640">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="consistency[ipopt]" time="0.002267">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="kkt_paper[ipopt]" time="0.002262">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="kkt_ipopt[ipopt]" time="0.002267">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="second_order[ipopt]" time="0.002267">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="reference_agreement[ipopt+fatrop]" time="0.001209">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="best_known[best_known]" time="0.011009">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="consistency[ipopt]" time="0.002676">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="kkt_paper[ipopt]" time="0.002676">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="kkt_ipopt[ipopt]" time="0.002463">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="second_order[ipopt]" time="0.002676">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="reference_agreement[ipopt+fatrop]" time="0.000964">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="best_known[best_known]" time="0.013849">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="consistency[ipopt]" time="0.002674">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="kkt_paper[ipopt]" time="0.002674">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="kkt_ipopt[ipopt]" time="0.002466">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="second_order[ipopt]" time="0.002674">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="reference_agreement[ipopt+fatrop]" time="0.001436">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="best_known[best_known]" time="0.014854">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="consistency[ipopt]" time="0.003012">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="kkt_paper[ipopt]" time="0.003012">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="kkt_ipopt[ipopt]" time="0.002480">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="second_order[ipopt]" time="0.003012">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="reference_agreement[ipopt+fatrop]" time="0.001625">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="best_known[best_known]" time="0.012516">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="consistency[ipopt]" time="0.002294">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="kkt_paper[ipopt]" time="0.002294">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="kkt_ipopt[ipopt]" time="0.002058">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="second_order[ipopt]" time="0.002294">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="reference_agreement[ipopt+fatrop]" time="0.001095">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="best_known[best_known]" time="0.001797">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="consistency[ipopt]" time="0.002814">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="kkt_paper[ipopt]" time="0.002698">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="kkt_ipopt[ipopt]" time="0.002814">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="second_order[ipopt]" time="0.002814">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="reference_agreement[ipopt+fatrop]" time="0.001314">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="best_known[best_known]" time="0.002048">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="consistency[ipopt]" time="0.002393">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="kkt_paper[ipopt]" time="0.002393">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="kkt_ipopt[ipopt]" time="0.001917">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="second_order[ipopt]" time="0.002393">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="reference_agreement[ipopt+fatrop]" time="0.001106">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="best_known[best_known]" time="0.002065">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="consistency[ipopt]" time="0.002983">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="kkt_paper[ipopt]" time="0.002800">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="kkt_ipopt[ipopt]" time="0.002983">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="second_order[ipopt]" time="0.002983">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="reference_agreement[ipopt+fatrop]" time="0.001419">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="best_known[best_known]" time="0.045554">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="consistency[ipopt]" time="0.002561">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="kkt_paper[ipopt]" time="0.002561">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="kkt_ipopt[ipopt]" time="0.002287">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="second_order[ipopt]" time="0.002561">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="reference_agreement[ipopt+fatrop]" time="0.001455">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="best_known[best_known]" time="0.023859">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="consistency[ipopt]" time="0.002194">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="kkt_paper[ipopt]" time="0.002194">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="kkt_ipopt[ipopt]" time="0.002001">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="second_order[ipopt]" time="0.002194">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="reference_agreement[ipopt+fatrop]" time="0.000854">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="best_known[best_known]" time="0.001594">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="consistency[ipopt]" time="0.002834">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="kkt_paper[ipopt]" time="0.002741">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="kkt_ipopt[ipopt]" time="0.002834">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="second_order[ipopt]" time="0.002834">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="reference_agreement[ipopt+fatrop]" time="0.000989">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="best_known[best_known]" time="0.013673">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="consistency[ipopt]" time="0.002400">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="kkt_paper[ipopt]" time="0.002400">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="kkt_ipopt[ipopt]" time="0.002134">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="second_order[ipopt]" time="0.002400">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="reference_agreement[ipopt+fatrop]" time="0.001251">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="best_known[best_known]" time="0.002464">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="consistency[ipopt]" time="0.002865">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="kkt_paper[ipopt]" time="0.002801">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="kkt_ipopt[ipopt]" time="0.002865">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="second_order[ipopt]" time="0.002865">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="reference_agreement[ipopt+fatrop]" time="0.001084">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="best_known[best_known]" time="0.012582">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="consistency[ipopt]" time="0.002668">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="kkt_paper[ipopt]" time="0.002668">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="kkt_ipopt[ipopt]" time="0.002426">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="second_order[ipopt]" time="0.002668">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="reference_agreement[ipopt+fatrop]" time="0.001230">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="best_known[best_known]" time="0.097110">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="consistency[ipopt]" time="0.002158">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="kkt_paper[ipopt]" time="0.002158">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="kkt_ipopt[ipopt]" time="0.001952">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="second_order[ipopt]" time="0.002158">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="reference_agreement[ipopt+fatrop]" time="0.001329">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="best_known[best_known]" time="0.002394">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="consistency[ipopt]" time="0.002226">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="kkt_paper[ipopt]" time="0.002226">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="kkt_ipopt[ipopt]" time="0.001948">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="second_order[ipopt]" time="0.002226">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="reference_agreement[ipopt+fatrop]" time="0.001114">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="best_known[best_known]" time="0.001933">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="consistency[ipopt]" time="0.005330">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="kkt_paper[ipopt]" time="0.005330">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="kkt_ipopt[ipopt]" time="0.005017">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="second_order[ipopt]" time="0.005330">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="reference_agreement[ipopt+fatrop]" time="0.002212">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="best_known[best_known]" time="0.022828">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="consistency[ipopt]" time="0.002131">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="kkt_paper[ipopt]" time="0.002131">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="kkt_ipopt[ipopt]" time="0.001984">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="second_order[ipopt]" time="0.002131">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="reference_agreement[ipopt+fatrop]" time="0.000827">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="best_known[best_known]" time="0.002266">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="consistency[ipopt]" time="0.003857">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="kkt_paper[ipopt]" time="0.003857">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="kkt_ipopt[ipopt]" time="0.002899">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="second_order[ipopt]" time="0.003857">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="reference_agreement[ipopt+fatrop]" time="0.001760">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="best_known[best_known]" time="0.003172">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="consistency[ipopt]" time="0.001914">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="kkt_paper[ipopt]" time="0.001914">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="kkt_ipopt[ipopt]" time="0.001867">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="second_order[ipopt]" time="0.001914">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="reference_agreement[ipopt+fatrop]" time="0.001110">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="best_known[best_known]" time="0.002025">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="consistency[ipopt]" time="0.003904">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="kkt_paper[ipopt]" time="0.003904">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="kkt_ipopt[ipopt]" time="0.003758">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="second_order[ipopt]" time="0.003904">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="reference_agreement[ipopt+fatrop]" time="0.001716">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="best_known[best_known]" time="0.024994">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="consistency[ipopt]" time="0.003183">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="kkt_paper[ipopt]" time="0.003183">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="kkt_ipopt[ipopt]" time="0.002763">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="second_order[ipopt]" time="0.003183">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="reference_agreement[ipopt+fatrop]" time="0.001595">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="best_known[best_known]" time="0.029421">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="consistency[ipopt]" time="0.004019">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="kkt_paper[ipopt]" time="0.004019">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="kkt_ipopt[ipopt]" time="0.003789">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="second_order[ipopt]" time="0.004019">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="reference_agreement[ipopt+fatrop]" time="0.001917">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="best_known[best_known]" time="0.015129">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="consistency[ipopt]" time="0.002458">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="kkt_paper[ipopt]" time="0.002458">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="kkt_ipopt[ipopt]" time="0.002385">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="second_order[ipopt]" time="0.002458">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="reference_agreement[ipopt+fatrop]" time="0.000923">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="best_known[best_known]" time="0.001934">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="consistency[ipopt]" time="0.002521">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="kkt_paper[ipopt]" time="0.002521">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="kkt_ipopt[ipopt]" time="0.002019">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="second_order[ipopt]" time="0.002521">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="reference_agreement[ipopt+fatrop]" time="0.001285">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="best_known[best_known]" time="0.002182">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="consistency[ipopt]" time="0.005606">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="kkt_paper[ipopt]" time="0.005517">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="kkt_ipopt[ipopt]" time="0.005606">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="second_order[ipopt]" time="0.005606">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="reference_agreement[ipopt+fatrop]" time="0.002033">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="best_known[best_known]" time="0.025612">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="consistency[ipopt]" time="0.006638">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="kkt_paper[ipopt]" time="0.006638">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="kkt_ipopt[ipopt]" time="0.006402">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="second_order[ipopt]" time="0.006638">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="reference_agreement[ipopt+fatrop]" time="0.002509">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="best_known[best_known]" time="0.024317">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="consistency[ipopt]" time="0.003953">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="kkt_paper[ipopt]" time="0.003953">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="kkt_ipopt[ipopt]" time="0.003218">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="second_order[ipopt]" time="0.003953">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="reference_agreement[ipopt+fatrop]" time="0.001676">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="best_known[best_known]" time="0.015544">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="consistency[ipopt]" time="0.002949">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="kkt_paper[ipopt]" time="0.002949">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="kkt_ipopt[ipopt]" time="0.002658">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="second_order[ipopt]" time="0.002949">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="reference_agreement[ipopt+fatrop]" time="0.001328">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="best_known[best_known]" time="0.012582">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="consistency[ipopt]" time="0.003062">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="kkt_paper[ipopt]" time="0.003062">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="kkt_ipopt[ipopt]" time="0.002932">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="second_order[ipopt]" time="0.003062">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="reference_agreement[ipopt+fatrop]" time="0.001435">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="best_known[best_known]" time="0.002447">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="consistency[ipopt]" time="0.003750">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="kkt_paper[ipopt]" time="0.003750">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="kkt_ipopt[ipopt]" time="0.003491">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="second_order[ipopt]" time="0.003750">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="reference_agreement[ipopt+fatrop]" time="0.001662">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="best_known[best_known]" time="0.003643">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="consistency[ipopt]" time="0.003114">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="kkt_paper[ipopt]" time="0.002925">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="kkt_ipopt[ipopt]" time="0.003114">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="second_order[ipopt]" time="0.003114">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="reference_agreement[ipopt+fatrop]" time="0.001305">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="best_known[best_known]" time="0.025072">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="consistency[ipopt]" time="0.002371">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="kkt_paper[ipopt]" time="0.002371">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="kkt_ipopt[ipopt]" time="0.001921">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="second_order[ipopt]" time="0.002371">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="reference_agreement[ipopt+fatrop]" time="0.001234">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="best_known[best_known]" time="0.002591">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="consistency[ipopt]" time="0.002513">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="kkt_paper[ipopt]" time="0.002284">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="kkt_ipopt[ipopt]" time="0.002513">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="second_order[ipopt]" time="0.002513">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="reference_agreement[ipopt+fatrop]" time="0.000864">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="best_known[best_known]" time="0.001903">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="consistency[ipopt]" time="0.002974">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="kkt_paper[ipopt]" time="0.002974">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="kkt_ipopt[ipopt]" time="0.002737">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="second_order[ipopt]" time="0.002974">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="reference_agreement[ipopt+fatrop]" time="0.001405">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="best_known[best_known]" time="0.014478">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="consistency[ipopt]" time="0.003172">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="kkt_paper[ipopt]" time="0.003172">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="kkt_ipopt[ipopt]" time="0.002889">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="second_order[ipopt]" time="0.003172">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="reference_agreement[ipopt+fatrop]" time="0.001454">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="best_known[best_known]" time="0.002266">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="consistency[ipopt]" time="0.003228">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="kkt_paper[ipopt]" time="0.002826">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="kkt_ipopt[ipopt]" time="0.003228">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="second_order[ipopt]" time="0.003228">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="reference_agreement[ipopt+fatrop]" time="0.001384">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="best_known[best_known]" time="0.002399">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="consistency[ipopt]" time="0.003011">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="kkt_paper[ipopt]" time="0.003011">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="kkt_ipopt[ipopt]" time="0.002821">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="second_order[ipopt]" time="0.003011">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="reference_agreement[ipopt+fatrop]" time="0.001265">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="best_known[best_known]" time="0.026173">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="consistency[ipopt]" time="0.002017">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="kkt_paper[ipopt]" time="0.002017">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="kkt_ipopt[ipopt]" time="0.001703">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="second_order[ipopt]" time="0.002017">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="reference_agreement[ipopt+fatrop]" time="0.001040">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="best_known[best_known]" time="0.001957">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="consistency[ipopt]" time="0.002509">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="kkt_paper[ipopt]" time="0.002509">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="kkt_ipopt[ipopt]" time="0.002250">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="second_order[ipopt]" time="0.002509">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="reference_agreement[ipopt+fatrop]" time="0.000941">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="best_known[best_known]" time="0.001893">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="consistency[ipopt]" time="0.004089">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="kkt_paper[ipopt]" time="0.004089">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="kkt_ipopt[ipopt]" time="0.003328">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="second_order[ipopt]" time="0.004089">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="reference_agreement[ipopt+fatrop]" time="0.001779">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="best_known[best_known]" time="0.015906">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="consistency[ipopt]" time="0.004404">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="kkt_paper[ipopt]" time="0.003919">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="kkt_ipopt[ipopt]" time="0.004404">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="second_order[ipopt]" time="0.004404">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="reference_agreement[ipopt+fatrop]" time="0.001432">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="best_known[best_known]" time="0.015344">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="consistency[ipopt]" time="0.002375">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="kkt_paper[ipopt]" time="0.002242">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="kkt_ipopt[ipopt]" time="0.002375">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="second_order[ipopt]" time="0.002375">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="reference_agreement[ipopt+fatrop]" time="0.000856">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="global_convex[ipopt]" time="0.002375">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="best_known[best_known]" time="0.001865">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="consistency[ipopt]" time="0.003558">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="kkt_paper[ipopt]" time="0.003558">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="kkt_ipopt[ipopt]" time="0.003041">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="second_order[ipopt]" time="0.003558">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="reference_agreement[ipopt+fatrop]" time="0.001363">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="best_known[best_known]" time="0.001991">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="consistency[ipopt]" time="0.003072">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="kkt_paper[ipopt]" time="0.003072">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="kkt_ipopt[ipopt]" time="0.002432">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="second_order[ipopt]" time="0.003072">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="reference_agreement[ipopt+fatrop]" time="0.001486">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="best_known[best_known]" time="0.001942">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="consistency[ipopt]" time="0.004092">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="kkt_paper[ipopt]" time="0.004092">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="kkt_ipopt[ipopt]" time="0.003290">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="second_order[ipopt]" time="0.004092">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="reference_agreement[ipopt+fatrop]" time="0.001778">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="best_known[best_known]" time="0.024226">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="consistency[ipopt]" time="0.002100">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="kkt_paper[ipopt]" time="0.002100">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="kkt_ipopt[ipopt]" time="0.001924">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="second_order[ipopt]" time="0.002100">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="reference_agreement[ipopt+fatrop]" time="0.001313">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="best_known[best_known]" time="0.001753">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="consistency[ipopt]" time="0.003167">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="kkt_paper[ipopt]" time="0.003167">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="kkt_ipopt[ipopt]" time="0.002807">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="second_order[ipopt]" time="0.003167">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="reference_agreement[ipopt+fatrop]" time="0.001291">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="best_known[best_known]" time="0.020026">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="consistency[ipopt]" time="0.002874">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="kkt_paper[ipopt]" time="0.002874">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="kkt_ipopt[ipopt]" time="0.002736">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="second_order[ipopt]" time="0.002874">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="reference_agreement[ipopt+fatrop]" time="0.000943">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="best_known[best_known]" time="0.018058">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="consistency[ipopt]" time="0.003707">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="kkt_paper[ipopt]" time="0.003707">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="kkt_ipopt[ipopt]" time="0.003129">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="second_order[ipopt]" time="0.003707">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="reference_agreement[ipopt+fatrop]" time="0.001573">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="best_known[best_known]" time="0.001973">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="consistency[ipopt]" time="0.002589">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="kkt_paper[ipopt]" time="0.002589">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="kkt_ipopt[ipopt]" time="0.002475">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="second_order[ipopt]" time="0.002589">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="reference_agreement[ipopt+fatrop]" time="0.001204">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="global_convex[ipopt]" time="0.002589">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="best_known[best_known]" time="0.002312">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="consistency[ipopt]" time="0.003919">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="kkt_paper[ipopt]" time="0.003868">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="kkt_ipopt[ipopt]" time="0.003919">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="second_order[ipopt]" time="0.003919">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="reference_agreement[ipopt+fatrop]" time="0.001713">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="best_known[best_known]" time="0.002728">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="consistency[ipopt]" time="0.002236">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="kkt_paper[ipopt]" time="0.002236">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="kkt_ipopt[ipopt]" time="0.002046">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="second_order[ipopt]" time="0.002236">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="reference_agreement[ipopt+fatrop]" time="0.001325">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="best_known[best_known]" time="0.002056">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="consistency[ipopt]" time="0.003566">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="kkt_paper[ipopt]" time="0.003566">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="kkt_ipopt[ipopt]" time="0.002941">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="second_order[ipopt]" time="0.003566">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="reference_agreement[ipopt+fatrop]" time="0.001558">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="best_known[best_known]" time="0.013523">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="consistency[ipopt]" time="0.002386">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="kkt_paper[ipopt]" time="0.002386">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="kkt_ipopt[ipopt]" time="0.001932">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="second_order[ipopt]" time="0.002386">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="reference_agreement[ipopt+fatrop]" time="0.000970">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="global_convex[ipopt]" time="0.002386">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="best_known[best_known]" time="0.001754">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="consistency[ipopt]" time="0.003498">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="kkt_paper[ipopt]" time="0.003498">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="kkt_ipopt[ipopt]" time="0.002995">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="second_order[ipopt]" time="0.003498">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="reference_agreement[ipopt+fatrop]" time="0.001428">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="best_known[best_known]" time="0.001921">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="consistency[ipopt]" time="0.002725">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="kkt_paper[ipopt]" time="0.002725">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="kkt_ipopt[ipopt]" time="0.002405">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="second_order[ipopt]" time="0.002725">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="reference_agreement[ipopt+fatrop]" time="0.000859">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="best_known[best_known]" time="0.001588">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="consistency[ipopt]" time="0.002632">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="kkt_paper[ipopt]" time="0.002632">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="kkt_ipopt[ipopt]" time="0.002625">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="second_order[ipopt]" time="0.002632">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="reference_agreement[ipopt+fatrop]" time="0.001048">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="best_known[best_known]" time="0.013421">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="consistency[ipopt]" time="0.004215">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="kkt_paper[ipopt]" time="0.004215">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="kkt_ipopt[ipopt]" time="0.003754">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="second_order[ipopt]" time="0.004215">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="reference_agreement[ipopt+fatrop]" time="0.001828">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="best_known[best_known]" time="0.003304">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="consistency[ipopt]" time="0.003573">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="kkt_paper[ipopt]" time="0.003573">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="kkt_ipopt[ipopt]" time="0.003232">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="second_order[ipopt]" time="0.003573">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="reference_agreement[ipopt+fatrop]" time="0.001484">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="best_known[best_known]" time="0.013275">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="consistency[ipopt]" time="0.003941">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="kkt_paper[ipopt]" time="0.003941">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="kkt_ipopt[ipopt]" time="0.002573">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="second_order[ipopt]" time="0.003941">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="reference_agreement[ipopt+fatrop]" time="0.001283">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="best_known[best_known]" time="0.002049">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="consistency[ipopt]" time="0.003330">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="kkt_paper[ipopt]" time="0.003219">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="kkt_ipopt[ipopt]" time="0.003330">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="second_order[ipopt]" time="0.003330">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="reference_agreement[ipopt+fatrop]" time="0.001129">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="best_known[best_known]" time="0.015106">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="consistency[ipopt]" time="0.001948">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="kkt_paper[ipopt]" time="0.001948">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="kkt_ipopt[ipopt]" time="0.001743">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="second_order[ipopt]" time="0.001948">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="reference_agreement[ipopt+fatrop]" time="0.001137">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="best_known[best_known]" time="0.001678">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="consistency[ipopt]" time="0.004142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="kkt_paper[ipopt]" time="0.004142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="kkt_ipopt[ipopt]" time="0.003246">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="second_order[ipopt]" time="0.004142">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="reference_agreement[ipopt+fatrop]" time="0.001781">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="best_known[best_known]" time="0.002656">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="consistency[ipopt]" time="0.003334">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="kkt_paper[ipopt]" time="0.002640">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="kkt_ipopt[ipopt]" time="0.003334">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="second_order[ipopt]" time="0.003334">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="reference_agreement[ipopt+fatrop]" time="0.001400">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="best_known[best_known]" time="0.002023">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="consistency[ipopt]" time="0.003147">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="kkt_paper[ipopt]" time="0.003147">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="kkt_ipopt[ipopt]" time="0.002406">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="second_order[ipopt]" time="0.003147">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="reference_agreement[ipopt+fatrop]" time="0.001388">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="best_known[best_known]" time="0.002436">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="consistency[ipopt]" time="0.003128">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="kkt_paper[ipopt]" time="0.003034">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="kkt_ipopt[ipopt]" time="0.003128">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="second_order[ipopt]" time="0.003128">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="reference_agreement[ipopt+fatrop]" time="0.001326">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="best_known[best_known]" time="0.001938">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="consistency[ipopt]" time="0.003978">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="kkt_paper[ipopt]" time="0.003978">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="kkt_ipopt[ipopt]" time="0.003514">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="second_order[ipopt]" time="0.003978">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="reference_agreement[ipopt+fatrop]" time="0.001943">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="best_known[best_known]" time="0.003029">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="consistency[ipopt]" time="0.001999">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="kkt_paper[ipopt]" time="0.001999">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="kkt_ipopt[ipopt]" time="0.001686">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="second_order[ipopt]" time="0.001999">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="reference_agreement[ipopt+fatrop]" time="0.000997">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="best_known[best_known]" time="0.001650">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="consistency[ipopt]" time="0.003990">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="kkt_paper[ipopt]" time="0.003990">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="kkt_ipopt[ipopt]" time="0.003574">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="second_order[ipopt]" time="0.003990">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="reference_agreement[ipopt+fatrop]" time="0.001699">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="best_known[best_known]" time="0.002536">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="consistency[ipopt]" time="0.002492">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="kkt_paper[ipopt]" time="0.002492">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="kkt_ipopt[ipopt]" time="0.002220">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="second_order[ipopt]" time="0.002492">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="reference_agreement[ipopt+fatrop]" time="0.000871">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="best_known[best_known]" time="0.002241">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="consistency[ipopt]" time="0.003508">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="kkt_paper[ipopt]" time="0.003508">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="kkt_ipopt[ipopt]" time="0.002955">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="second_order[ipopt]" time="0.003508">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="reference_agreement[ipopt+fatrop]" time="0.001984">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="best_known[best_known]" time="0.002222">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="consistency[ipopt]" time="0.002644">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="kkt_paper[ipopt]" time="0.002644">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="kkt_ipopt[ipopt]" time="0.002598">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="second_order[ipopt]" time="0.002644">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="reference_agreement[ipopt+fatrop]" time="0.001099">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="best_known[best_known]" time="0.002185">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="consistency[ipopt]" time="0.002878">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="kkt_paper[ipopt]" time="0.002842">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="kkt_ipopt[ipopt]" time="0.002878">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="second_order[ipopt]" time="0.002878">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="reference_agreement[ipopt+fatrop]" time="0.001895">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="best_known[best_known]" time="0.002771">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="consistency[ipopt]" time="0.003471">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="kkt_paper[ipopt]" time="0.003471">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="kkt_ipopt[ipopt]" time="0.003133">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="second_order[ipopt]" time="0.003471">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="reference_agreement[ipopt+fatrop]" time="0.001224">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="best_known[best_known]" time="0.011152">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="consistency[ipopt]" time="0.003128">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="kkt_paper[ipopt]" time="0.003128">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="kkt_ipopt[ipopt]" time="0.002430">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="second_order[ipopt]" time="0.003128">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="reference_agreement[ipopt+fatrop]" time="0.001498">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="best_known[best_known]" time="0.002409">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="consistency[ipopt]" time="0.002047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="kkt_paper[ipopt]" time="0.002047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="kkt_ipopt[ipopt]" time="0.002001">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="second_order[ipopt]" time="0.002047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="reference_agreement[ipopt+fatrop]" time="0.000855">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="best_known[best_known]" time="0.002168">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="consistency[ipopt]" time="0.003401">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="kkt_paper[ipopt]" time="0.003401">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="kkt_ipopt[ipopt]" time="0.003030">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="second_order[ipopt]" time="0.003401">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="reference_agreement[ipopt+fatrop]" time="0.001345">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="best_known[best_known]" time="0.002560">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="consistency[ipopt]" time="0.002611">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="kkt_paper[ipopt]" time="0.002611">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="kkt_ipopt[ipopt]" time="0.002227">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="second_order[ipopt]" time="0.002611">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="reference_agreement[ipopt+fatrop]" time="0.001136">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="best_known[best_known]" time="0.002036">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="consistency[ipopt]" time="0.003791">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="kkt_paper[ipopt]" time="0.003791">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="kkt_ipopt[ipopt]" time="0.003423">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="second_order[ipopt]" time="0.003791">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="reference_agreement[ipopt+fatrop]" time="0.001903">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="best_known[best_known]" time="0.002409">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="consistency[ipopt]" time="0.003591">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="kkt_paper[ipopt]" time="0.003540">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="kkt_ipopt[ipopt]" time="0.003591">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="second_order[ipopt]" time="0.003591">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="reference_agreement[ipopt+fatrop]" time="0.001019">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="best_known[best_known]" time="0.012781">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="consistency[ipopt]" time="0.002812">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="kkt_paper[ipopt]" time="0.002707">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="kkt_ipopt[ipopt]" time="0.002812">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="second_order[ipopt]" time="0.002812">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="reference_agreement[ipopt+fatrop]" time="0.001573">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="best_known[best_known]" time="0.002715">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="consistency[ipopt]" time="0.013057">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="kkt_paper[ipopt]" time="0.013034">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="kkt_ipopt[ipopt]" time="0.013057">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="second_order[ipopt]" time="0.013057">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="reference_agreement[ipopt+fatrop]" time="0.006766">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="best_known[best_known]" time="0.533292">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="consistency[ipopt]" time="0.007043">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="kkt_paper[ipopt]" time="0.007043">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="kkt_ipopt[ipopt]" time="0.006395">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="second_order[ipopt]" time="0.007043">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="reference_agreement[ipopt+fatrop]" time="0.005435">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="best_known[best_known]" time="0.102032">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="consistency[ipopt]" time="0.005674">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="kkt_paper[ipopt]" time="0.005674">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="kkt_ipopt[ipopt]" time="0.004935">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="second_order[ipopt]" time="0.005674">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="reference_agreement[ipopt+fatrop]" time="0.004677">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="best_known[best_known]" time="0.026561">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="consistency[ipopt]" time="0.010476">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="kkt_paper[ipopt]" time="0.010476">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="kkt_ipopt[ipopt]" time="0.009844">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="second_order[ipopt]" time="0.010476">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="reference_agreement[ipopt+fatrop]" time="0.007943">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="best_known[best_known]" time="0.041486">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_safety[ipopt]" time="0.003106">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_timing[ipopt]" time="0.003106">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_agreement[ipopt]" time="0.003063">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_gap[ipopt]" time="0.003063">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_safety[ipopt]" time="0.003161">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_timing[ipopt]" time="0.003161">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_agreement[ipopt]" time="0.003161">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_gap[ipopt]" time="0.003161">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_safety[ipopt]" time="0.003352">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_timing[ipopt]" time="0.003352">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_agreement[ipopt]" time="0.003352">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_gap[ipopt]" time="0.003352">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_safety[ipopt]" time="0.002727">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_timing[ipopt]" time="0.002727">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_agreement[ipopt]" time="0.002727">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_gap[ipopt]" time="0.002727">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_safety[ipopt]" time="0.002173">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_timing[ipopt]" time="0.002173">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_agreement[ipopt]" time="0.002173">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_gap[ipopt]" time="0.002173">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_safety[ipopt]" time="0.002759">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_timing[ipopt]" time="0.002759">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_agreement[ipopt]" time="0.002759">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_gap[ipopt]" time="0.002759">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_safety[ipopt]" time="0.002568">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_timing[ipopt]" time="0.002568">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_agreement[ipopt]" time="0.002536">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_gap[ipopt]" time="0.002536">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_safety[ipopt]" time="0.002365">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_timing[ipopt]" time="0.002365">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_agreement[ipopt]" time="0.002365">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_gap[ipopt]" time="0.002365">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_safety[ipopt]" time="0.002498">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_timing[ipopt]" time="0.002498">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_agreement[ipopt]" time="0.002498">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_gap[ipopt]" time="0.002498">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_safety[ipopt]" time="0.002461">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_timing[ipopt]" time="0.002461">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_agreement[ipopt]" time="0.002461">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_gap[ipopt]" time="0.002461">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_safety[ipopt]" time="0.002726">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_timing[ipopt]" time="0.002726">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_agreement[ipopt]" time="0.002724">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_gap[ipopt]" time="0.002724">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_safety[ipopt]" time="0.002695">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_timing[ipopt]" time="0.002695">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_agreement[ipopt]" time="0.002695">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_gap[ipopt]" time="0.002695">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_safety[ipopt]" time="0.003786">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_timing[ipopt]" time="0.003786">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_agreement[ipopt]" time="0.003786">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_gap[ipopt]" time="0.003786">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_safety[ipopt]" time="0.002523">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_timing[ipopt]" time="0.002523">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_agreement[ipopt]" time="0.002472">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_gap[ipopt]" time="0.002472">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_safety[ipopt]" time="0.002326">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_timing[ipopt]" time="0.002326">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_agreement[ipopt]" time="0.002326">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_gap[ipopt]" time="0.002326">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_safety[ipopt]" time="0.002942">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_timing[ipopt]" time="0.002942">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_agreement[ipopt]" time="0.002903">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_gap[ipopt]" time="0.002903">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="consistency[ipopt]" time="0.002177">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="kkt_paper[ipopt]" time="0.002177">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="kkt_ipopt[ipopt]" time="0.001909">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="second_order[ipopt]" time="0.002177">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="reference_agreement[ipopt+fatrop]" time="0.000904">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="best_known[best_known]" time="0.001297">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="consistency[ipopt]" time="0.002630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="kkt_paper[ipopt]" time="0.002630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="kkt_ipopt[ipopt]" time="0.002184">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="second_order[ipopt]" time="0.002630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="reference_agreement[ipopt+fatrop]" time="0.000985">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="best_known[best_known]" time="0.001750">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="consistency[ipopt]" time="0.006510">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="kkt_paper[ipopt]" time="0.006510">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="kkt_ipopt[ipopt]" time="0.006300">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="second_order[ipopt]" time="0.006510">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="reference_agreement[ipopt+fatrop]" time="0.002119">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="best_known[best_known]" time="0.016262">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="consistency[ipopt]" time="0.002982">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="kkt_paper[ipopt]" time="0.002982">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="kkt_ipopt[ipopt]" time="0.002595">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="second_order[ipopt]" time="0.002982">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="reference_agreement[ipopt+fatrop]" time="0.001352">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="best_known[best_known]" time="0.028045">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="consistency[ipopt]" time="0.002513">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="kkt_paper[ipopt]" time="0.002513">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="kkt_ipopt[ipopt]" time="0.002194">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="second_order[ipopt]" time="0.002513">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="reference_agreement[ipopt+fatrop]" time="0.001144">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="best_known[best_known]" time="0.019134">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="consistency[ipopt]" time="0.003094">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="kkt_paper[ipopt]" time="0.003094">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="kkt_ipopt[ipopt]" time="0.002790">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="second_order[ipopt]" time="0.003094">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="reference_agreement[ipopt+fatrop]" time="0.001262">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="best_known[best_known]" time="0.001418">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="consistency[ipopt]" time="0.003630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="kkt_paper[ipopt]" time="0.003630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="kkt_ipopt[ipopt]" time="0.003057">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="second_order[ipopt]" time="0.003630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="reference_agreement[ipopt+fatrop]" time="0.001219">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="best_known[best_known]" time="0.001858">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="consistency[ipopt]" time="0.003488">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="kkt_paper[ipopt]" time="0.003488">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="kkt_ipopt[ipopt]" time="0.003256">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="second_order[ipopt]" time="0.003488">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="reference_agreement[ipopt+fatrop]" time="0.001658">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="best_known[best_known]" time="0.026616">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="consistency[ipopt]" time="0.005873">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="kkt_paper[ipopt]" time="0.005873">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="kkt_ipopt[ipopt]" time="0.005809">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="second_order[ipopt]" time="0.005873">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="reference_agreement[ipopt+fatrop]" time="0.002047">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="best_known[best_known]" time="0.025646">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="consistency[ipopt]" time="0.002707">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="kkt_paper[ipopt]" time="0.002707">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="kkt_ipopt[ipopt]" time="0.002302">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="second_order[ipopt]" time="0.002707">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="reference_agreement[ipopt+fatrop]" time="0.001218">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="best_known[best_known]" time="0.001766">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="consistency[ipopt]" time="0.003044">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="kkt_paper[ipopt]" time="0.003044">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="kkt_ipopt[ipopt]" time="0.002581">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="second_order[ipopt]" time="0.003044">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="reference_agreement[ipopt+fatrop]" time="0.001173">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="best_known[best_known]" time="0.012605">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="consistency[ipopt]" time="0.002723">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="kkt_paper[ipopt]" time="0.002723">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="kkt_ipopt[ipopt]" time="0.002400">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="second_order[ipopt]" time="0.002723">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="reference_agreement[ipopt+fatrop]" time="0.001124">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="best_known[best_known]" time="0.026668">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="consistency[ipopt]" time="0.003107">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="kkt_paper[ipopt]" time="0.003107">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="kkt_ipopt[ipopt]" time="0.002752">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="second_order[ipopt]" time="0.003107">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="reference_agreement[ipopt+fatrop]" time="0.001655">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="best_known[best_known]" time="0.002490">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="consistency[ipopt]" time="0.003108">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="kkt_paper[ipopt]" time="0.003108">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="kkt_ipopt[ipopt]" time="0.003096">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="second_order[ipopt]" time="0.003108">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="reference_agreement[ipopt+fatrop]" time="0.001535">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="best_known[best_known]" time="0.027676">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="consistency[ipopt]" time="0.004161">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="kkt_paper[ipopt]" time="0.004161">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="kkt_ipopt[ipopt]" time="0.003416">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="second_order[ipopt]" time="0.004161">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="reference_agreement[ipopt+fatrop]" time="0.001592">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="best_known[best_known]" time="0.016047">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="consistency[ipopt]" time="0.003081">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="kkt_paper[ipopt]" time="0.003081">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="kkt_ipopt[ipopt]" time="0.002839">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="second_order[ipopt]" time="0.003081">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="reference_agreement[ipopt+fatrop]" time="0.001308">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="best_known[best_known]" time="0.011881">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="consistency[ipopt]" time="0.003204">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="kkt_paper[ipopt]" time="0.003204">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="kkt_ipopt[ipopt]" time="0.002744">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="second_order[ipopt]" time="0.003204">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="reference_agreement[ipopt+fatrop]" time="0.001312">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="best_known[best_known]" time="0.001844">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="consistency[ipopt]" time="0.003687">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="kkt_paper[ipopt]" time="0.003687">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="kkt_ipopt[ipopt]" time="0.003117">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="second_order[ipopt]" time="0.003687">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="reference_agreement[ipopt+fatrop]" time="0.001485">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="best_known[best_known]" time="0.012899">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="consistency[ipopt]" time="0.005552">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="kkt_paper[ipopt]" time="0.005552">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="kkt_ipopt[ipopt]" time="0.005259">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="second_order[ipopt]" time="0.005552">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="reference_agreement[ipopt+fatrop]" time="0.001740">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="best_known[best_known]" time="0.043733">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="consistency[ipopt]" time="0.005264">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="kkt_paper[ipopt]" time="0.005264">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="kkt_ipopt[ipopt]" time="0.005080">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="second_order[ipopt]" time="0.005264">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="reference_agreement[ipopt+fatrop]" time="0.002249">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="best_known[best_known]" time="0.028342">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="consistency[ipopt]" time="0.004805">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="kkt_paper[ipopt]" time="0.004805">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="kkt_ipopt[ipopt]" time="0.004101">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="second_order[ipopt]" time="0.004805">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="reference_agreement[ipopt+fatrop]" time="0.000985">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="best_known[best_known]" time="0.001474">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="consistency[ipopt]" time="0.002630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="kkt_paper[ipopt]" time="0.002630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="kkt_ipopt[ipopt]" time="0.002330">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="second_order[ipopt]" time="0.002630">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="reference_agreement[ipopt+fatrop]" time="0.001236">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="best_known[best_known]" time="0.011800">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="consistency[ipopt]" time="0.002641">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="kkt_paper[ipopt]" time="0.002641">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="kkt_ipopt[ipopt]" time="0.002602">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="second_order[ipopt]" time="0.002641">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="reference_agreement[ipopt+fatrop]" time="0.001251">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="best_known[best_known]" time="0.011941">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="consistency[ipopt]" time="0.004668">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="kkt_paper[ipopt]" time="0.004668">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="kkt_ipopt[ipopt]" time="0.004215">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="second_order[ipopt]" time="0.004668">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="reference_agreement[ipopt+fatrop]" time="0.001646">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="best_known[best_known]" time="0.026331">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="consistency[ipopt]" time="0.006510">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="kkt_paper[ipopt]" time="0.006510">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="kkt_ipopt[ipopt]" time="0.005954">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="second_order[ipopt]" time="0.006510">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="reference_agreement[ipopt+fatrop]" time="0.002691">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="best_known[best_known]" time="0.033551">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="consistency[ipopt]" time="0.003047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="kkt_paper[ipopt]" time="0.003047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="kkt_ipopt[ipopt]" time="0.003022">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="second_order[ipopt]" time="0.003047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="reference_agreement[ipopt+fatrop]" time="0.001208">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="best_known[best_known]" time="0.001922">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="consistency[ipopt]" time="0.007177">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="kkt_paper[ipopt]" time="0.007177">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="kkt_ipopt[ipopt]" time="0.006594">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="second_order[ipopt]" time="0.007177">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="reference_agreement[ipopt+fatrop]" time="0.005431">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="best_known[best_known]" time="0.005859">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="consistency[ipopt]" time="0.002231">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="kkt_paper[ipopt]" time="0.002231">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="kkt_ipopt[ipopt]" time="0.001805">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="second_order[ipopt]" time="0.002231">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="reference_agreement[ipopt+fatrop]" time="0.001089">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="best_known[best_known]" time="0.001652">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="consistency[ipopt]" time="0.007895">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="kkt_paper[ipopt]" time="0.007895">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="kkt_ipopt[ipopt]" time="0.007008">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="second_order[ipopt]" time="0.007895">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="reference_agreement[ipopt+fatrop]" time="0.006827">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="best_known[best_known]" time="0.056759">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="consistency[ipopt]" time="0.002791">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="kkt_paper[ipopt]" time="0.002791">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="kkt_ipopt[ipopt]" time="0.002385">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="second_order[ipopt]" time="0.002791">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="reference_agreement[ipopt+fatrop]" time="0.001324">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="best_known[best_known]" time="0.065956">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="consistency[ipopt]" time="0.002739">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="kkt_paper[ipopt]" time="0.002739">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="kkt_ipopt[ipopt]" time="0.002286">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="second_order[ipopt]" time="0.002739">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="reference_agreement[ipopt+fatrop]" time="0.001197">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="best_known[best_known]" time="0.002196">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="consistency[ipopt]" time="0.003487">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="kkt_paper[ipopt]" time="0.003487">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="kkt_ipopt[ipopt]" time="0.003237">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="second_order[ipopt]" time="0.003487">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="reference_agreement[ipopt+fatrop]" time="0.001683">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="best_known[best_known]" time="0.015946">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="consistency[ipopt]" time="0.003486">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="kkt_paper[ipopt]" time="0.003427">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="kkt_ipopt[ipopt]" time="0.003486">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="second_order[ipopt]" time="0.003486">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="reference_agreement[ipopt+fatrop]" time="0.001756">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="best_known[best_known]" time="0.002562">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="consistency[ipopt]" time="0.003792">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="kkt_paper[ipopt]" time="0.003644">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="kkt_ipopt[ipopt]" time="0.003792">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="second_order[ipopt]" time="0.003792">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="reference_agreement[ipopt+fatrop]" time="0.001554">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="best_known[best_known]" time="0.020811">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="consistency[ipopt]" time="0.004449">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="kkt_paper[ipopt]" time="0.004449">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="kkt_ipopt[ipopt]" time="0.003959">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="second_order[ipopt]" time="0.004449">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="reference_agreement[ipopt+fatrop]" time="0.001839">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="best_known[best_known]" time="0.027823">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="consistency[ipopt]" time="0.002715">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="kkt_paper[ipopt]" time="0.002715">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="kkt_ipopt[ipopt]" time="0.002355">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="second_order[ipopt]" time="0.002715">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="reference_agreement[ipopt+fatrop]" time="0.001250">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="best_known[best_known]" time="0.001526">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_safety[ipopt]" time="0.002609">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_timing[ipopt]" time="0.002609">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_agreement[ipopt]" time="0.002609">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_gap[ipopt]" time="0.002609">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_safety[ipopt]" time="0.002315">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_timing[ipopt]" time="0.002315">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_agreement[ipopt]" time="0.002315">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_gap[ipopt]" time="0.002315">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="(suite).(suite)" name="gap_policy[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="suite" />
        <property name="tolerances" value="share share_margin" />
      </properties>
    </testcase>
  </testsuite>
</testsuites>