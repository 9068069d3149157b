<?xml version='1.0' encoding='utf-8'?>
<testsuites tests="2633" failures="0" errors="0" skipped="0">
  <testsuite name="ocp-verify" tests="2633" failures="0" errors="0" skipped="0">
    <properties>
      <property name="revision" value="95709ce924d1" />
      <property name="versions" value="python=3.11.7 numpy=2.4.6 scipy=1.17.1 numba=0.68.1 casadi=3.8.2 cvxpy=1.9.3 clarabel=0.11.1" />
      <property name="machine" value="x86_64 Linux cores=2" />
      <property name="suite" value="default" />
      <property name="seed" value="0" />
      <property name="families" value="(all)" />
      <property name="audited" value="paper" />
      <property name="reference" value="ipopt" />
      <property name="config" value="(defaults)" />
      <property name="config_fingerprint" value="70164e28c7800c2a" />
    </properties>
    <testcase classname="paper.fig1" name="consistency[paper]" time="0.003034">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="consistency[ipopt]" time="0.005826">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="kkt_paper[paper]" time="0.003034">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="kkt_ipopt[ipopt]" time="0.005826">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="second_order[paper]" time="0.003034">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="second_order[ipopt]" time="0.005826">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="reference_agreement[ipopt+fatrop]" time="0.002480">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="best_known[best_known]" time="0.033986">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig1" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="consistency[paper]" time="0.000776">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="consistency[ipopt]" time="0.012785">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="kkt_paper[paper]" time="0.000776">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="kkt_ipopt[ipopt]" time="0.012785">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="second_order[paper]" time="0.000776">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="second_order[ipopt]" time="0.012785">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="reference_agreement[ipopt+fatrop]" time="0.001480">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="best_known[best_known]" time="0.060378">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2a" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="consistency[paper]" time="0.000833">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="consistency[ipopt]" time="0.004454">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="kkt_paper[paper]" time="0.000833">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="kkt_ipopt[ipopt]" time="0.004454">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="second_order[paper]" time="0.000833">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="second_order[ipopt]" time="0.004454">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="reference_agreement[ipopt+fatrop]" time="0.002138">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="best_known[best_known]" time="0.072512">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig2b" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="consistency[paper]" time="0.000488">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="consistency[ipopt]" time="0.003462">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="kkt_paper[paper]" time="0.000488">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="kkt_ipopt[ipopt]" time="0.003462">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="second_order[paper]" time="0.000488">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="second_order[ipopt]" time="0.003462">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="reference_agreement[ipopt+fatrop]" time="0.001727">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="best_known[best_known]" time="0.002393">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.fig3" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="consistency[paper]" time="0.000123">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="consistency[ipopt]" time="0.003883">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="kkt_paper[paper]" time="0.000123">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="kkt_ipopt[ipopt]" time="0.003883">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="second_order[paper]" time="0.000123">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="second_order[ipopt]" time="0.003883">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="reference_agreement[ipopt+fatrop]" time="0.001132">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="best_known[best_known]" time="0.002844">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-1" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="consistency[paper]" time="0.000087">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="consistency[ipopt]" time="0.002569">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="kkt_paper[paper]" time="0.000087">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="kkt_ipopt[ipopt]" time="0.002569">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="second_order[paper]" time="0.000087">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="second_order[ipopt]" time="0.002569">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="reference_agreement[ipopt+fatrop]" time="0.000835">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="best_known[best_known]" time="0.001812">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-2" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="consistency[paper]" time="0.000126">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="consistency[ipopt]" time="0.011389">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="kkt_paper[paper]" time="0.000126">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="kkt_ipopt[ipopt]" time="0.011389">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="second_order[paper]" time="0.000126">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="second_order[ipopt]" time="0.011389">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="reference_agreement[ipopt+fatrop]" time="0.001492">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="best_known[best_known]" time="0.002111">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-3" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="consistency[paper]" time="0.000072">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="consistency[ipopt]" time="0.002437">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="kkt_paper[paper]" time="0.000072">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="kkt_ipopt[ipopt]" time="0.002437">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="second_order[paper]" time="0.000072">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="second_order[ipopt]" time="0.002437">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="reference_agreement[ipopt+fatrop]" time="0.000988">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="best_known[best_known]" time="0.002006">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-4" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="consistency[paper]" time="0.000346">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="consistency[ipopt]" time="0.003740">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="kkt_paper[paper]" time="0.000346">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="kkt_ipopt[ipopt]" time="0.003740">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="second_order[paper]" time="0.000346">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="second_order[ipopt]" time="0.003740">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="reference_agreement[ipopt+fatrop]" time="0.001613">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="best_known[best_known]" time="0.002596">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-easy-5" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="consistency[paper]" time="0.000143">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="consistency[ipopt]" time="0.004042">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="kkt_paper[paper]" time="0.000143">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="kkt_ipopt[ipopt]" time="0.004042">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="second_order[paper]" time="0.000143">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="second_order[ipopt]" time="0.004042">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="reference_agreement[ipopt+fatrop]" time="0.002201">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="best_known[best_known]" time="0.016540">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-1" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="consistency[paper]" time="0.000158">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="consistency[ipopt]" time="0.004382">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="kkt_paper[paper]" time="0.000158">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="kkt_ipopt[ipopt]" time="0.004382">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="second_order[paper]" time="0.000158">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="second_order[ipopt]" time="0.004382">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="reference_agreement[ipopt+fatrop]" time="0.001636">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="best_known[best_known]" time="0.047172">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-2" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="consistency[paper]" time="0.000216">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="consistency[ipopt]" time="0.005252">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="kkt_paper[paper]" time="0.000216">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="kkt_ipopt[ipopt]" time="0.005252">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="second_order[paper]" time="0.000216">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="second_order[ipopt]" time="0.005252">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="reference_agreement[ipopt+fatrop]" time="0.002727">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="best_known[best_known]" time="0.060957">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-3" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="consistency[paper]" time="0.000276">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="consistency[ipopt]" time="0.006647">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="kkt_paper[paper]" time="0.000276">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="kkt_ipopt[ipopt]" time="0.006647">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="second_order[paper]" time="0.000276">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="second_order[ipopt]" time="0.006647">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="reference_agreement[ipopt+fatrop]" time="0.002420">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="best_known[best_known]" time="0.127608">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-4" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="consistency[paper]" time="0.000138">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="consistency[ipopt]" time="0.004440">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="kkt_paper[paper]" time="0.000138">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="kkt_ipopt[ipopt]" time="0.004440">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="second_order[paper]" time="0.000138">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="second_order[ipopt]" time="0.004440">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="reference_agreement[ipopt+fatrop]" time="0.001921">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="best_known[best_known]" time="0.220398">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="paper.table1-complex-5" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="consistency[paper]" time="0.000064">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="consistency[ipopt]" time="0.002488">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="kkt_paper[paper]" time="0.000064">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="kkt_ipopt[ipopt]" time="0.002488">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="second_order[paper]" time="0.000064">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="second_order[ipopt]" time="0.002488">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="reference_agreement[ipopt+fatrop]" time="0.000575">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="global_convex[paper]" time="0.000064">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="global_convex[ipopt]" time="0.002488">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="best_known[best_known]" time="0.001608">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="consistency[paper]" time="0.000135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="consistency[ipopt]" time="0.002787">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="kkt_paper[paper]" time="0.000135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="kkt_ipopt[ipopt]" time="0.002787">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="second_order[paper]" time="0.000135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="second_order[ipopt]" time="0.002787">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="reference_agreement[ipopt+fatrop]" time="0.001445">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="global_convex[paper]" time="0.000135">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="global_convex[ipopt]" time="0.002787">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="best_known[best_known]" time="0.001426">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="consistency[paper]" time="0.000172">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="consistency[ipopt]" time="0.002945">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="kkt_paper[paper]" time="0.000172">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="kkt_ipopt[ipopt]" time="0.002945">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="second_order[paper]" time="0.000172">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="second_order[ipopt]" time="0.002945">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="reference_agreement[ipopt+fatrop]" time="0.001387">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="global_convex[paper]" time="0.000172">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="global_convex[ipopt]" time="0.002945">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="best_known[best_known]" time="0.001925">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="consistency[paper]" time="0.000480">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="consistency[ipopt]" time="0.003454">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="kkt_paper[paper]" time="0.000480">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="kkt_ipopt[ipopt]" time="0.003454">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="second_order[paper]" time="0.000480">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="second_order[ipopt]" time="0.003454">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="reference_agreement[ipopt+fatrop]" time="0.001202">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="global_convex[paper]" time="0.000480">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="global_convex[ipopt]" time="0.003454">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="best_known[best_known]" time="0.002077">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="consistency[paper]" time="0.000076">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="consistency[ipopt]" time="0.002451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="kkt_paper[paper]" time="0.000076">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="kkt_ipopt[ipopt]" time="0.002451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="second_order[paper]" time="0.000076">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="second_order[ipopt]" time="0.002451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="reference_agreement[ipopt+fatrop]" time="0.001144">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="global_convex[paper]" time="0.000076">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="global_convex[ipopt]" time="0.002451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="best_known[best_known]" time="0.001419">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="consistency[paper]" time="0.000376">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="consistency[ipopt]" time="0.003386">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="kkt_paper[paper]" time="0.000376">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="kkt_ipopt[ipopt]" time="0.003386">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="second_order[paper]" time="0.000376">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="second_order[ipopt]" time="0.003386">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="reference_agreement[ipopt+fatrop]" time="0.001916">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="global_convex[paper]" time="0.000376">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="global_convex[ipopt]" time="0.003386">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="best_known[best_known]" time="0.002714">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="consistency[paper]" time="0.000130">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="consistency[ipopt]" time="0.002301">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="kkt_paper[paper]" time="0.000130">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="kkt_ipopt[ipopt]" time="0.002301">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="second_order[paper]" time="0.000130">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="second_order[ipopt]" time="0.002301">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="reference_agreement[ipopt+fatrop]" time="0.001292">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="global_convex[paper]" time="0.000130">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="global_convex[ipopt]" time="0.002301">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="best_known[best_known]" time="0.002282">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="consistency[paper]" time="0.004846">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="consistency[ipopt]" time="0.005375">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="kkt_paper[paper]" time="0.004846">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="kkt_ipopt[ipopt]" time="0.005375">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="second_order[paper]" time="0.004846">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="second_order[ipopt]" time="0.005375">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="reference_agreement[ipopt+fatrop]" time="0.002548">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="global_convex[paper]" time="0.004846">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="global_convex[ipopt]" time="0.005375">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="best_known[best_known]" time="0.001745">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="consistency[paper]" time="0.000074">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="consistency[ipopt]" time="0.002666">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="kkt_paper[paper]" time="0.000074">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="kkt_ipopt[ipopt]" time="0.002666">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="second_order[paper]" time="0.000074">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="second_order[ipopt]" time="0.002666">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="reference_agreement[ipopt+fatrop]" time="0.001198">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="global_convex[paper]" time="0.000074">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="global_convex[ipopt]" time="0.002666">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="best_known[best_known]" time="0.001584">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="consistency[paper]" time="0.001215">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="consistency[ipopt]" time="0.002518">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="kkt_paper[paper]" time="0.001215">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="kkt_ipopt[ipopt]" time="0.002518">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="second_order[paper]" time="0.001215">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="second_order[ipopt]" time="0.002518">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="reference_agreement[ipopt+fatrop]" time="0.000865">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="global_convex[paper]" time="0.001215">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="global_convex[ipopt]" time="0.002518">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="best_known[best_known]" time="0.001811">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="consistency[paper]" time="0.000147">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="consistency[ipopt]" time="0.001619">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="kkt_paper[paper]" time="0.000147">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="kkt_ipopt[ipopt]" time="0.001619">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="second_order[paper]" time="0.000147">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="second_order[ipopt]" time="0.001619">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="reference_agreement[ipopt+fatrop]" time="0.000873">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="global_convex[paper]" time="0.000147">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="global_convex[ipopt]" time="0.001619">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="best_known[best_known]" time="0.001217">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="consistency[paper]" time="0.000230">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="consistency[ipopt]" time="0.008393">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="kkt_paper[paper]" time="0.000230">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="kkt_ipopt[ipopt]" time="0.008393">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="second_order[paper]" time="0.000230">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="second_order[ipopt]" time="0.008393">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="reference_agreement[ipopt+fatrop]" time="0.003112">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="global_convex[paper]" time="0.000230">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="global_convex[ipopt]" time="0.008393">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="best_known[best_known]" time="0.001838">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="consistency[paper]" time="0.000071">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="consistency[ipopt]" time="0.001777">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="kkt_paper[paper]" time="0.000071">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="kkt_ipopt[ipopt]" time="0.001777">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="second_order[paper]" time="0.000071">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="second_order[ipopt]" time="0.001777">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="reference_agreement[ipopt+fatrop]" time="0.000936">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="global_convex[paper]" time="0.000071">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="global_convex[ipopt]" time="0.001777">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="best_known[best_known]" time="0.001372">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="consistency[paper]" time="0.000219">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="consistency[ipopt]" time="0.002620">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="kkt_paper[paper]" time="0.000219">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="kkt_ipopt[ipopt]" time="0.002620">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="second_order[paper]" time="0.000219">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="second_order[ipopt]" time="0.002620">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="reference_agreement[ipopt+fatrop]" time="0.001309">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="global_convex[paper]" time="0.000219">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="global_convex[ipopt]" time="0.002620">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="best_known[best_known]" time="0.002325">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="consistency[paper]" time="0.000282">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="consistency[ipopt]" time="0.003356">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="kkt_paper[paper]" time="0.000282">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="kkt_ipopt[ipopt]" time="0.003356">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="second_order[paper]" time="0.000282">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="second_order[ipopt]" time="0.003356">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="reference_agreement[ipopt+fatrop]" time="0.001543">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="global_convex[paper]" time="0.000282">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="global_convex[ipopt]" time="0.003356">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="best_known[best_known]" time="0.002321">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="consistency[paper]" time="0.000798">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="consistency[ipopt]" time="0.002425">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="kkt_paper[paper]" time="0.000798">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="kkt_ipopt[ipopt]" time="0.002425">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="second_order[paper]" time="0.000798">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="second_order[ipopt]" time="0.002425">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="reference_agreement[ipopt+fatrop]" time="0.000976">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="global_convex[paper]" time="0.000798">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="global_convex[ipopt]" time="0.002425">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="best_known[best_known]" time="0.002332">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="consistency[paper]" time="0.000065">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="consistency[ipopt]" time="0.002042">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="kkt_paper[paper]" time="0.000065">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="kkt_ipopt[ipopt]" time="0.002042">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="second_order[paper]" time="0.000065">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="second_order[ipopt]" time="0.002042">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="reference_agreement[ipopt+fatrop]" time="0.000543">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="global_convex[paper]" time="0.000065">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="global_convex[ipopt]" time="0.002042">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="best_known[best_known]" time="0.001112">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="consistency[paper]" time="0.000144">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="consistency[ipopt]" time="0.002468">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="kkt_paper[paper]" time="0.000144">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="kkt_ipopt[ipopt]" time="0.002468">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="second_order[paper]" time="0.000144">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="second_order[ipopt]" time="0.002468">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="reference_agreement[ipopt+fatrop]" time="0.000871">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="global_convex[paper]" time="0.000144">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="global_convex[ipopt]" time="0.002468">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="best_known[best_known]" time="0.001390">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="consistency[paper]" time="0.000741">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="consistency[ipopt]" time="0.007916">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="kkt_paper[paper]" time="0.000741">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="kkt_ipopt[ipopt]" time="0.007916">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="second_order[paper]" time="0.000741">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="second_order[ipopt]" time="0.007916">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="reference_agreement[ipopt+fatrop]" time="0.000857">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="global_convex[paper]" time="0.000741">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="global_convex[ipopt]" time="0.007916">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="best_known[best_known]" time="0.002078">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="consistency[paper]" time="0.003799">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="consistency[ipopt]" time="0.002614">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="kkt_paper[paper]" time="0.003799">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="kkt_ipopt[ipopt]" time="0.002614">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="second_order[paper]" time="0.003799">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="second_order[ipopt]" time="0.002614">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="reference_agreement[ipopt+fatrop]" time="0.000875">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="global_convex[paper]" time="0.003799">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="global_convex[ipopt]" time="0.002614">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="best_known[best_known]" time="0.001836">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="consistency[paper]" time="0.000095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="consistency[ipopt]" time="0.001861">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="kkt_paper[paper]" time="0.000095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="kkt_ipopt[ipopt]" time="0.001861">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="second_order[paper]" time="0.000095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="second_order[ipopt]" time="0.001861">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="reference_agreement[ipopt+fatrop]" time="0.000690">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="global_convex[paper]" time="0.000095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="global_convex[ipopt]" time="0.001861">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="best_known[best_known]" time="0.001517">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="consistency[paper]" time="0.000237">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="consistency[ipopt]" time="0.003721">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="kkt_paper[paper]" time="0.000237">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="kkt_ipopt[ipopt]" time="0.003721">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="second_order[paper]" time="0.000237">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="second_order[ipopt]" time="0.003721">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="reference_agreement[ipopt+fatrop]" time="0.001300">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="global_convex[paper]" time="0.000237">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="global_convex[ipopt]" time="0.003721">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="best_known[best_known]" time="0.002269">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="consistency[paper]" time="0.000119">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="consistency[ipopt]" time="0.002067">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="kkt_paper[paper]" time="0.000119">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="kkt_ipopt[ipopt]" time="0.002067">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="second_order[paper]" time="0.000119">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="second_order[ipopt]" time="0.002067">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="reference_agreement[ipopt+fatrop]" time="0.000675">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="global_convex[paper]" time="0.000119">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="global_convex[ipopt]" time="0.002067">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="best_known[best_known]" time="0.001497">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="consistency[paper]" time="0.000830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="consistency[ipopt]" time="0.006334">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="kkt_paper[paper]" time="0.000830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="kkt_ipopt[ipopt]" time="0.006334">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="second_order[paper]" time="0.000830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="second_order[ipopt]" time="0.006334">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="reference_agreement[ipopt+fatrop]" time="0.002576">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="global_convex[paper]" time="0.000830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="global_convex[ipopt]" time="0.006334">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="best_known[best_known]" time="0.003264">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="convex.convex-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="consistency[paper]" time="0.000109">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="consistency[ipopt]" time="0.003721">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="kkt_paper[paper]" time="0.000109">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="kkt_ipopt[ipopt]" time="0.003721">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="second_order[paper]" time="0.000109">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="second_order[ipopt]" time="0.003721">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="reference_agreement[ipopt+fatrop]" time="0.001292">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="best_known[best_known]" time="0.010630">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="consistency[paper]" time="0.000175">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="consistency[ipopt]" time="0.002858">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="kkt_paper[paper]" time="0.000175">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="kkt_ipopt[ipopt]" time="0.002858">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="second_order[paper]" time="0.000175">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="second_order[ipopt]" time="0.002858">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="reference_agreement[ipopt+fatrop]" time="0.001260">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="best_known[best_known]" time="0.018732">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="consistency[paper]" time="0.000160">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="consistency[ipopt]" time="0.005324">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="kkt_paper[paper]" time="0.000160">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="kkt_ipopt[ipopt]" time="0.005324">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="second_order[paper]" time="0.000160">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="second_order[ipopt]" time="0.005324">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="reference_agreement[ipopt+fatrop]" time="0.001788">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="best_known[best_known]" time="0.019532">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="consistency[paper]" time="0.000161">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="consistency[ipopt]" time="0.003414">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="kkt_paper[paper]" time="0.000161">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="kkt_ipopt[ipopt]" time="0.003414">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="second_order[paper]" time="0.000161">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="second_order[ipopt]" time="0.003414">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="reference_agreement[ipopt+fatrop]" time="0.001848">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="best_known[best_known]" time="0.023841">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="consistency[paper]" time="0.000117">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="consistency[ipopt]" time="0.003393">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="kkt_paper[paper]" time="0.000117">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="kkt_ipopt[ipopt]" time="0.003393">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="second_order[paper]" time="0.000117">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="second_order[ipopt]" time="0.003393">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="reference_agreement[ipopt+fatrop]" time="0.001403">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="best_known[best_known]" time="0.024851">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="consistency[paper]" time="0.000112">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="consistency[ipopt]" time="0.002878">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="kkt_paper[paper]" time="0.000112">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="kkt_ipopt[ipopt]" time="0.002878">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="second_order[paper]" time="0.000112">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="second_order[ipopt]" time="0.002878">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="reference_agreement[ipopt+fatrop]" time="0.001483">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="best_known[best_known]" time="0.002563">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="consistency[paper]" time="0.000101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="consistency[ipopt]" time="0.002623">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="kkt_paper[paper]" time="0.000101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="kkt_ipopt[ipopt]" time="0.002623">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="second_order[paper]" time="0.000101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="second_order[ipopt]" time="0.002623">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="reference_agreement[ipopt+fatrop]" time="0.001011">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="best_known[best_known]" time="0.012598">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="consistency[paper]" time="0.000100">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="consistency[ipopt]" time="0.002871">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="kkt_paper[paper]" time="0.000100">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="kkt_ipopt[ipopt]" time="0.002871">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="second_order[paper]" time="0.000100">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="second_order[ipopt]" time="0.002871">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="reference_agreement[ipopt+fatrop]" time="0.001165">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="best_known[best_known]" time="0.013597">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="consistency[paper]" time="0.000371">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="consistency[ipopt]" time="0.004400">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="kkt_paper[paper]" time="0.000371">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="kkt_ipopt[ipopt]" time="0.004400">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="second_order[paper]" time="0.000371">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="second_order[ipopt]" time="0.004400">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="reference_agreement[ipopt+fatrop]" time="0.002016">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="best_known[best_known]" time="0.016393">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="consistency[paper]" time="0.000181">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="consistency[ipopt]" time="0.003355">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="kkt_paper[paper]" time="0.000181">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="kkt_ipopt[ipopt]" time="0.003355">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="second_order[paper]" time="0.000181">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="second_order[ipopt]" time="0.003355">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="reference_agreement[ipopt+fatrop]" time="0.001239">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="best_known[best_known]" time="0.015265">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="consistency[paper]" time="0.000107">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="consistency[ipopt]" time="0.003683">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="kkt_paper[paper]" time="0.000107">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="kkt_ipopt[ipopt]" time="0.003683">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="second_order[paper]" time="0.000107">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="second_order[ipopt]" time="0.003683">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="reference_agreement[ipopt+fatrop]" time="0.001085">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="best_known[best_known]" time="0.002300">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="consistency[paper]" time="0.000110">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="consistency[ipopt]" time="0.002671">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="kkt_paper[paper]" time="0.000110">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="kkt_ipopt[ipopt]" time="0.002671">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="second_order[paper]" time="0.000110">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="second_order[ipopt]" time="0.002671">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="reference_agreement[ipopt+fatrop]" time="0.001217">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="best_known[best_known]" time="0.002037">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="consistency[paper]" time="0.000080">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="consistency[ipopt]" time="0.001923">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="kkt_paper[paper]" time="0.000080">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="kkt_ipopt[ipopt]" time="0.001923">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="second_order[paper]" time="0.000080">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="second_order[ipopt]" time="0.001923">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="reference_agreement[ipopt+fatrop]" time="0.000739">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="best_known[best_known]" time="0.001786">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="consistency[paper]" time="0.000120">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="consistency[ipopt]" time="0.002925">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="kkt_paper[paper]" time="0.000120">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="kkt_ipopt[ipopt]" time="0.002925">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="second_order[paper]" time="0.000120">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="second_order[ipopt]" time="0.002925">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="reference_agreement[ipopt+fatrop]" time="0.000989">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="best_known[best_known]" time="0.043341">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="consistency[paper]" time="0.000199">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="consistency[ipopt]" time="0.003999">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="kkt_paper[paper]" time="0.000199">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="kkt_ipopt[ipopt]" time="0.003999">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="second_order[paper]" time="0.000199">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="second_order[ipopt]" time="0.003999">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="reference_agreement[ipopt+fatrop]" time="0.001974">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="best_known[best_known]" time="0.030309">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="consistency[paper]" time="0.000082">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="consistency[ipopt]" time="0.002107">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="kkt_paper[paper]" time="0.000082">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="kkt_ipopt[ipopt]" time="0.002107">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="second_order[paper]" time="0.000082">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="second_order[ipopt]" time="0.002107">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="reference_agreement[ipopt+fatrop]" time="0.000945">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="best_known[best_known]" time="0.001705">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="consistency[paper]" time="0.000170">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="consistency[ipopt]" time="0.002847">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="kkt_paper[paper]" time="0.000170">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="kkt_ipopt[ipopt]" time="0.002847">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="second_order[paper]" time="0.000170">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="second_order[ipopt]" time="0.002847">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="reference_agreement[ipopt+fatrop]" time="0.001408">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="best_known[best_known]" time="0.017664">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="consistency[paper]" time="0.000138">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="consistency[ipopt]" time="0.002128">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="kkt_paper[paper]" time="0.000138">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="kkt_ipopt[ipopt]" time="0.002128">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="second_order[paper]" time="0.000138">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="second_order[ipopt]" time="0.002128">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="reference_agreement[ipopt+fatrop]" time="0.001512">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="best_known[best_known]" time="0.002042">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="consistency[paper]" time="0.000113">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="consistency[ipopt]" time="0.002727">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="kkt_paper[paper]" time="0.000113">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="kkt_ipopt[ipopt]" time="0.002727">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="second_order[paper]" time="0.000113">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="second_order[ipopt]" time="0.002727">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="reference_agreement[ipopt+fatrop]" time="0.001246">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="best_known[best_known]" time="0.012846">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="consistency[paper]" time="0.000192">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="consistency[ipopt]" time="0.004536">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="kkt_paper[paper]" time="0.000192">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="kkt_ipopt[ipopt]" time="0.004536">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="second_order[paper]" time="0.000192">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="second_order[ipopt]" time="0.004536">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="reference_agreement[ipopt+fatrop]" time="0.002207">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="best_known[best_known]" time="0.142324">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="consistency[paper]" time="0.000101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="consistency[ipopt]" time="0.002073">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="kkt_paper[paper]" time="0.000101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="kkt_ipopt[ipopt]" time="0.002073">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="second_order[paper]" time="0.000101">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="second_order[ipopt]" time="0.002073">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="reference_agreement[ipopt+fatrop]" time="0.000780">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="best_known[best_known]" time="0.001946">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="consistency[paper]" time="0.000070">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="consistency[ipopt]" time="0.001916">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="kkt_paper[paper]" time="0.000070">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="kkt_ipopt[ipopt]" time="0.001916">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="second_order[paper]" time="0.000070">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="second_order[ipopt]" time="0.001916">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="reference_agreement[ipopt+fatrop]" time="0.000994">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="best_known[best_known]" time="0.001799">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="consistency[paper]" time="0.000167">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="consistency[ipopt]" time="0.006797">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="kkt_paper[paper]" time="0.000167">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="kkt_ipopt[ipopt]" time="0.006797">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="second_order[paper]" time="0.000167">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="second_order[ipopt]" time="0.006797">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="reference_agreement[ipopt+fatrop]" time="0.002147">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="best_known[best_known]" time="0.035004">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="consistency[paper]" time="0.000106">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="consistency[ipopt]" time="0.002231">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="kkt_paper[paper]" time="0.000106">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="kkt_ipopt[ipopt]" time="0.002231">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="second_order[paper]" time="0.000106">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="second_order[ipopt]" time="0.002231">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="reference_agreement[ipopt+fatrop]" time="0.001138">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="best_known[best_known]" time="0.001998">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m1.m1-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="consistency[paper]" time="0.000346">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="consistency[ipopt]" time="0.003497">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="kkt_paper[paper]" time="0.000346">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="kkt_ipopt[ipopt]" time="0.003497">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="second_order[paper]" time="0.000346">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="second_order[ipopt]" time="0.003497">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="reference_agreement[ipopt+fatrop]" time="0.001517">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="best_known[best_known]" time="0.011134">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="consistency[paper]" time="0.000667">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="consistency[ipopt]" time="0.004560">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="kkt_paper[paper]" time="0.000667">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="kkt_ipopt[ipopt]" time="0.004560">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="second_order[paper]" time="0.000667">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="second_order[ipopt]" time="0.004560">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="reference_agreement[ipopt+fatrop]" time="0.001502">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="best_known[best_known]" time="0.015133">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="consistency[paper]" time="0.000586">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="consistency[ipopt]" time="0.002819">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="kkt_paper[paper]" time="0.000586">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="kkt_ipopt[ipopt]" time="0.002819">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="second_order[paper]" time="0.000586">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="second_order[ipopt]" time="0.002819">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="reference_agreement[ipopt+fatrop]" time="0.001391">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="best_known[best_known]" time="0.014258">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="consistency[paper]" time="0.000660">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="consistency[ipopt]" time="0.003605">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="kkt_paper[paper]" time="0.000660">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="kkt_ipopt[ipopt]" time="0.003605">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="second_order[paper]" time="0.000660">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="second_order[ipopt]" time="0.003605">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="reference_agreement[ipopt+fatrop]" time="0.001944">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="best_known[best_known]" time="0.033450">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="consistency[paper]" time="0.000394">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="consistency[ipopt]" time="0.003202">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="kkt_paper[paper]" time="0.000394">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="kkt_ipopt[ipopt]" time="0.003202">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="second_order[paper]" time="0.000394">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="second_order[ipopt]" time="0.003202">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="reference_agreement[ipopt+fatrop]" time="0.001437">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="best_known[best_known]" time="0.024026">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="consistency[paper]" time="0.000124">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="consistency[ipopt]" time="0.002055">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="kkt_paper[paper]" time="0.000124">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="kkt_ipopt[ipopt]" time="0.002055">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="second_order[paper]" time="0.000124">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="second_order[ipopt]" time="0.002055">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="reference_agreement[ipopt+fatrop]" time="0.001291">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="best_known[best_known]" time="0.001849">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="consistency[paper]" time="0.000498">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="consistency[ipopt]" time="0.003220">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="kkt_paper[paper]" time="0.000498">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="kkt_ipopt[ipopt]" time="0.003220">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="second_order[paper]" time="0.000498">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="second_order[ipopt]" time="0.003220">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="reference_agreement[ipopt+fatrop]" time="0.001652">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="best_known[best_known]" time="0.014007">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="consistency[paper]" time="0.000471">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="consistency[ipopt]" time="0.002915">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="kkt_paper[paper]" time="0.000471">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="kkt_ipopt[ipopt]" time="0.002915">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="second_order[paper]" time="0.000471">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="second_order[ipopt]" time="0.002915">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="reference_agreement[ipopt+fatrop]" time="0.001256">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="best_known[best_known]" time="0.013694">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="consistency[paper]" time="0.000469">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="consistency[ipopt]" time="0.002831">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="kkt_paper[paper]" time="0.000469">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="kkt_ipopt[ipopt]" time="0.002831">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="second_order[paper]" time="0.000469">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="second_order[ipopt]" time="0.002831">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="reference_agreement[ipopt+fatrop]" time="0.001426">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="best_known[best_known]" time="0.014336">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="consistency[paper]" time="0.000713">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="consistency[ipopt]" time="0.002639">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="kkt_paper[paper]" time="0.000713">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="kkt_ipopt[ipopt]" time="0.002639">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="second_order[paper]" time="0.000713">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="second_order[ipopt]" time="0.002639">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="reference_agreement[ipopt+fatrop]" time="0.001552">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="best_known[best_known]" time="0.012625">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="consistency[paper]" time="0.000199">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="consistency[ipopt]" time="0.002199">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="kkt_paper[paper]" time="0.000199">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="kkt_ipopt[ipopt]" time="0.002199">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="second_order[paper]" time="0.000199">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="second_order[ipopt]" time="0.002199">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="reference_agreement[ipopt+fatrop]" time="0.001113">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="best_known[best_known]" time="0.001937">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="consistency[paper]" time="0.000275">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="consistency[ipopt]" time="0.002851">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="kkt_paper[paper]" time="0.000275">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="kkt_ipopt[ipopt]" time="0.002851">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="second_order[paper]" time="0.000275">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="second_order[ipopt]" time="0.002851">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="reference_agreement[ipopt+fatrop]" time="0.001793">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="best_known[best_known]" time="0.002976">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="consistency[paper]" time="0.000344">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="consistency[ipopt]" time="0.003234">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="kkt_paper[paper]" time="0.000344">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="kkt_ipopt[ipopt]" time="0.003234">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="second_order[paper]" time="0.000344">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="second_order[ipopt]" time="0.003234">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="reference_agreement[ipopt+fatrop]" time="0.001725">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="best_known[best_known]" time="0.002930">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="consistency[paper]" time="0.000359">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="consistency[ipopt]" time="0.003968">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="kkt_paper[paper]" time="0.000359">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="kkt_ipopt[ipopt]" time="0.003968">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="second_order[paper]" time="0.000359">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="second_order[ipopt]" time="0.003968">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="reference_agreement[ipopt+fatrop]" time="0.001919">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="best_known[best_known]" time="0.072628">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="consistency[paper]" time="0.000381">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="consistency[ipopt]" time="0.002501">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="kkt_paper[paper]" time="0.000381">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="kkt_ipopt[ipopt]" time="0.002501">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="second_order[paper]" time="0.000381">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="second_order[ipopt]" time="0.002501">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="reference_agreement[ipopt+fatrop]" time="0.001367">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="best_known[best_known]" time="0.022047">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="consistency[paper]" time="0.000159">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="consistency[ipopt]" time="0.002981">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="kkt_paper[paper]" time="0.000159">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="kkt_ipopt[ipopt]" time="0.002981">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="second_order[paper]" time="0.000159">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="second_order[ipopt]" time="0.002981">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="reference_agreement[ipopt+fatrop]" time="0.000988">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="best_known[best_known]" time="0.002212">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="consistency[paper]" time="0.000584">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="consistency[ipopt]" time="0.002830">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="kkt_paper[paper]" time="0.000584">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="kkt_ipopt[ipopt]" time="0.002830">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="second_order[paper]" time="0.000584">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="second_order[ipopt]" time="0.002830">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="reference_agreement[ipopt+fatrop]" time="0.001459">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="best_known[best_known]" time="0.012854">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="consistency[paper]" time="0.000262">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="consistency[ipopt]" time="0.002460">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="kkt_paper[paper]" time="0.000262">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="kkt_ipopt[ipopt]" time="0.002460">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="second_order[paper]" time="0.000262">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="second_order[ipopt]" time="0.002460">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="reference_agreement[ipopt+fatrop]" time="0.000909">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="best_known[best_known]" time="0.001801">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="consistency[paper]" time="0.000415">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="consistency[ipopt]" time="0.003963">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="kkt_paper[paper]" time="0.000415">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="kkt_ipopt[ipopt]" time="0.003963">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="second_order[paper]" time="0.000415">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="second_order[ipopt]" time="0.003963">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="reference_agreement[ipopt+fatrop]" time="0.001486">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="best_known[best_known]" time="0.014914">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="consistency[paper]" time="0.000446">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="consistency[ipopt]" time="0.006511">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="kkt_paper[paper]" time="0.000446">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="kkt_ipopt[ipopt]" time="0.006511">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="second_order[paper]" time="0.000446">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="second_order[ipopt]" time="0.006511">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="reference_agreement[ipopt+fatrop]" time="0.001513">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="best_known[best_known]" time="0.124674">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="consistency[paper]" time="0.000270">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="consistency[ipopt]" time="0.002892">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="kkt_paper[paper]" time="0.000270">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="kkt_ipopt[ipopt]" time="0.002892">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="second_order[paper]" time="0.000270">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="second_order[ipopt]" time="0.002892">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="reference_agreement[ipopt+fatrop]" time="0.001406">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="best_known[best_known]" time="0.001922">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="consistency[paper]" time="0.000254">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="consistency[ipopt]" time="0.002181">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="kkt_paper[paper]" time="0.000254">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="kkt_ipopt[ipopt]" time="0.002181">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="second_order[paper]" time="0.000254">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="second_order[ipopt]" time="0.002181">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="reference_agreement[ipopt+fatrop]" time="0.000961">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="best_known[best_known]" time="0.001845">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="consistency[paper]" time="0.000930">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="consistency[ipopt]" time="0.005275">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="kkt_paper[paper]" time="0.000930">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="kkt_ipopt[ipopt]" time="0.005275">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="second_order[paper]" time="0.000930">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="second_order[ipopt]" time="0.005275">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="reference_agreement[ipopt+fatrop]" time="0.002328">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="best_known[best_known]" time="0.022597">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="consistency[paper]" time="0.000455">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="consistency[ipopt]" time="0.001949">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="kkt_paper[paper]" time="0.000455">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="kkt_ipopt[ipopt]" time="0.001949">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="second_order[paper]" time="0.000455">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="second_order[ipopt]" time="0.001949">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="reference_agreement[ipopt+fatrop]" time="0.000905">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="best_known[best_known]" time="0.002376">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m2.m2-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="consistency[paper]" time="0.000364">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="consistency[ipopt]" time="0.002646">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="kkt_paper[paper]" time="0.000364">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="kkt_ipopt[ipopt]" time="0.002646">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="second_order[paper]" time="0.000364">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="second_order[ipopt]" time="0.002646">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="reference_agreement[ipopt+fatrop]" time="0.001478">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="best_known[best_known]" time="0.002805">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="consistency[paper]" time="0.000066">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="consistency[ipopt]" time="0.002534">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="kkt_paper[paper]" time="0.000066">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="kkt_ipopt[ipopt]" time="0.002534">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="second_order[paper]" time="0.000066">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="second_order[ipopt]" time="0.002534">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="reference_agreement[ipopt+fatrop]" time="0.000800">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="best_known[best_known]" time="0.001895">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="consistency[paper]" time="0.000557">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="consistency[ipopt]" time="0.005029">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="kkt_paper[paper]" time="0.000557">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="kkt_ipopt[ipopt]" time="0.005029">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="second_order[paper]" time="0.000557">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="second_order[ipopt]" time="0.005029">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="reference_agreement[ipopt+fatrop]" time="0.002094">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="best_known[best_known]" time="0.033182">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="consistency[paper]" time="0.000549">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="consistency[ipopt]" time="0.003196">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="kkt_paper[paper]" time="0.000549">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="kkt_ipopt[ipopt]" time="0.003196">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="second_order[paper]" time="0.000549">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="second_order[ipopt]" time="0.003196">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="reference_agreement[ipopt+fatrop]" time="0.002000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="best_known[best_known]" time="0.034947">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="consistency[paper]" time="0.000301">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="consistency[ipopt]" time="0.006425">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="kkt_paper[paper]" time="0.000301">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="kkt_ipopt[ipopt]" time="0.006425">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="second_order[paper]" time="0.000301">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="second_order[ipopt]" time="0.006425">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="reference_agreement[ipopt+fatrop]" time="0.002562">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="best_known[best_known]" time="0.021365">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="consistency[paper]" time="0.000088">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="consistency[ipopt]" time="0.002318">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="kkt_paper[paper]" time="0.000088">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="kkt_ipopt[ipopt]" time="0.002318">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="second_order[paper]" time="0.000088">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="second_order[ipopt]" time="0.002318">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="reference_agreement[ipopt+fatrop]" time="0.001166">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="best_known[best_known]" time="0.002615">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="consistency[paper]" time="0.000266">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="consistency[ipopt]" time="0.002165">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="kkt_paper[paper]" time="0.000266">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="kkt_ipopt[ipopt]" time="0.002165">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="second_order[paper]" time="0.000266">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="second_order[ipopt]" time="0.002165">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="reference_agreement[ipopt+fatrop]" time="0.000864">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="best_known[best_known]" time="0.002056">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="consistency[paper]" time="0.000508">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="consistency[ipopt]" time="0.007959">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="kkt_paper[paper]" time="0.000508">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="kkt_ipopt[ipopt]" time="0.007959">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="second_order[paper]" time="0.000508">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="second_order[ipopt]" time="0.007959">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="reference_agreement[ipopt+fatrop]" time="0.002511">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="best_known[best_known]" time="0.038544">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="consistency[paper]" time="0.000732">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="consistency[ipopt]" time="0.004737">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="kkt_paper[paper]" time="0.000732">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="kkt_ipopt[ipopt]" time="0.004737">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="second_order[paper]" time="0.000732">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="second_order[ipopt]" time="0.004737">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="reference_agreement[ipopt+fatrop]" time="0.002162">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="best_known[best_known]" time="0.021576">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="consistency[paper]" time="0.000628">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="consistency[ipopt]" time="0.004355">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="kkt_paper[paper]" time="0.000628">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="kkt_ipopt[ipopt]" time="0.004355">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="second_order[paper]" time="0.000628">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="second_order[ipopt]" time="0.004355">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="reference_agreement[ipopt+fatrop]" time="0.001867">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="best_known[best_known]" time="0.015256">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="consistency[paper]" time="0.000269">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="consistency[ipopt]" time="0.003255">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="kkt_paper[paper]" time="0.000269">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="kkt_ipopt[ipopt]" time="0.003255">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="second_order[paper]" time="0.000269">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="second_order[ipopt]" time="0.003255">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="reference_agreement[ipopt+fatrop]" time="0.001363">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="best_known[best_known]" time="0.012817">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="consistency[paper]" time="0.000201">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="consistency[ipopt]" time="0.003411">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="kkt_paper[paper]" time="0.000201">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="kkt_ipopt[ipopt]" time="0.003411">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="second_order[paper]" time="0.000201">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="second_order[ipopt]" time="0.003411">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="reference_agreement[ipopt+fatrop]" time="0.001378">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="best_known[best_known]" time="0.002436">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="consistency[paper]" time="0.000125">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="consistency[ipopt]" time="0.003325">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="kkt_paper[paper]" time="0.000125">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="kkt_ipopt[ipopt]" time="0.003325">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="second_order[paper]" time="0.000125">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="second_order[ipopt]" time="0.003325">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="reference_agreement[ipopt+fatrop]" time="0.001439">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="best_known[best_known]" time="0.003024">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="consistency[paper]" time="0.000464">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="consistency[ipopt]" time="0.005317">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="kkt_paper[paper]" time="0.000464">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="kkt_ipopt[ipopt]" time="0.005317">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="second_order[paper]" time="0.000464">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="second_order[ipopt]" time="0.005317">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="reference_agreement[ipopt+fatrop]" time="0.001853">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="best_known[best_known]" time="0.031777">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="consistency[paper]" time="0.000112">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="consistency[ipopt]" time="0.002593">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="kkt_paper[paper]" time="0.000112">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="kkt_ipopt[ipopt]" time="0.002593">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="second_order[paper]" time="0.000112">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="second_order[ipopt]" time="0.002593">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="reference_agreement[ipopt+fatrop]" time="0.001412">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="best_known[best_known]" time="0.002441">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="consistency[paper]" time="0.000109">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="consistency[ipopt]" time="0.003300">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="kkt_paper[paper]" time="0.000109">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="kkt_ipopt[ipopt]" time="0.003300">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="second_order[paper]" time="0.000109">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="second_order[ipopt]" time="0.003300">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="reference_agreement[ipopt+fatrop]" time="0.001212">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="best_known[best_known]" time="0.002437">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="consistency[paper]" time="0.000339">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="consistency[ipopt]" time="0.002835">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="kkt_paper[paper]" time="0.000339">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="kkt_ipopt[ipopt]" time="0.002835">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="second_order[paper]" time="0.000339">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="second_order[ipopt]" time="0.002835">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="reference_agreement[ipopt+fatrop]" time="0.001322">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="best_known[best_known]" time="0.014528">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="consistency[paper]" time="0.000141">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="consistency[ipopt]" time="0.003174">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="kkt_paper[paper]" time="0.000141">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="kkt_ipopt[ipopt]" time="0.003174">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="second_order[paper]" time="0.000141">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="second_order[ipopt]" time="0.003174">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="reference_agreement[ipopt+fatrop]" time="0.001533">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="best_known[best_known]" time="0.002290">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="consistency[paper]" time="0.000132">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="consistency[ipopt]" time="0.002853">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="kkt_paper[paper]" time="0.000132">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="kkt_ipopt[ipopt]" time="0.002853">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="second_order[paper]" time="0.000132">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="second_order[ipopt]" time="0.002853">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="reference_agreement[ipopt+fatrop]" time="0.001359">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="best_known[best_known]" time="0.002214">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="consistency[paper]" time="0.000230">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="consistency[ipopt]" time="0.003124">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="kkt_paper[paper]" time="0.000230">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="kkt_ipopt[ipopt]" time="0.003124">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="second_order[paper]" time="0.000230">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="second_order[ipopt]" time="0.003124">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="reference_agreement[ipopt+fatrop]" time="0.001175">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="best_known[best_known]" time="0.026446">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="consistency[paper]" time="0.000233">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="consistency[ipopt]" time="0.002444">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="kkt_paper[paper]" time="0.000233">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="kkt_ipopt[ipopt]" time="0.002444">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="second_order[paper]" time="0.000233">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="second_order[ipopt]" time="0.002444">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="reference_agreement[ipopt+fatrop]" time="0.001461">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="best_known[best_known]" time="0.002778">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="consistency[paper]" time="0.000067">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="consistency[ipopt]" time="0.005345">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="kkt_paper[paper]" time="0.000067">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="kkt_ipopt[ipopt]" time="0.005345">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="second_order[paper]" time="0.000067">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="second_order[ipopt]" time="0.005345">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="reference_agreement[ipopt+fatrop]" time="0.001721">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="best_known[best_known]" time="0.001939">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="consistency[paper]" time="0.000289">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="consistency[ipopt]" time="0.003997">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="kkt_paper[paper]" time="0.000289">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="kkt_ipopt[ipopt]" time="0.003997">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="second_order[paper]" time="0.000289">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="second_order[ipopt]" time="0.003997">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="reference_agreement[ipopt+fatrop]" time="0.001333">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="best_known[best_known]" time="0.014888">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="consistency[paper]" time="0.000558">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="consistency[ipopt]" time="0.003257">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="kkt_paper[paper]" time="0.000558">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="kkt_ipopt[ipopt]" time="0.003257">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="second_order[paper]" time="0.000558">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="second_order[ipopt]" time="0.003257">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="reference_agreement[ipopt+fatrop]" time="0.001765">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="best_known[best_known]" time="0.014748">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="random_m3.m3-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="consistency[paper]" time="0.001183">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="consistency[ipopt]" time="0.002190">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="kkt_paper[paper]" time="0.001183">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="kkt_ipopt[ipopt]" time="0.002190">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="second_order[paper]" time="0.001183">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="second_order[ipopt]" time="0.002190">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="reference_agreement[ipopt+fatrop]" time="0.000985">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="global_convex[paper]" time="0.001183">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="global_convex[ipopt]" time="0.002190">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="best_known[best_known]" time="0.001830">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="consistency[paper]" time="0.000592">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="consistency[ipopt]" time="0.002937">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="kkt_paper[paper]" time="0.000592">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="kkt_ipopt[ipopt]" time="0.002937">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="second_order[paper]" time="0.000592">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="second_order[ipopt]" time="0.002937">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="reference_agreement[ipopt+fatrop]" time="0.000967">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="best_known[best_known]" time="0.001699">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="consistency[paper]" time="0.002056">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="consistency[ipopt]" time="0.002873">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="kkt_paper[paper]" time="0.002056">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="kkt_ipopt[ipopt]" time="0.002873">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="second_order[paper]" time="0.002056">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="second_order[ipopt]" time="0.002873">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="reference_agreement[ipopt+fatrop]" time="0.001315">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="best_known[best_known]" time="0.001641">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="consistency[paper]" time="0.000753">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="consistency[ipopt]" time="0.004013">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="kkt_paper[paper]" time="0.000753">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="kkt_ipopt[ipopt]" time="0.004013">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="second_order[paper]" time="0.000753">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="second_order[ipopt]" time="0.004013">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="reference_agreement[ipopt+fatrop]" time="0.001643">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="best_known[best_known]" time="0.024551">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="consistency[paper]" time="0.000136">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="consistency[ipopt]" time="0.002229">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="kkt_paper[paper]" time="0.000136">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="kkt_ipopt[ipopt]" time="0.002229">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="second_order[paper]" time="0.000136">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="second_order[ipopt]" time="0.002229">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="reference_agreement[ipopt+fatrop]" time="0.000792">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="best_known[best_known]" time="0.001507">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="consistency[paper]" time="0.000476">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="consistency[ipopt]" time="0.003073">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="kkt_paper[paper]" time="0.000476">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="kkt_ipopt[ipopt]" time="0.003073">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="second_order[paper]" time="0.000476">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="second_order[ipopt]" time="0.003073">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="reference_agreement[ipopt+fatrop]" time="0.001261">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="best_known[best_known]" time="0.020034">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="consistency[paper]" time="0.000412">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="consistency[ipopt]" time="0.003992">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="kkt_paper[paper]" time="0.000412">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="kkt_ipopt[ipopt]" time="0.003992">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="second_order[paper]" time="0.000412">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="second_order[ipopt]" time="0.003992">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="reference_agreement[ipopt+fatrop]" time="0.001129">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="best_known[best_known]" time="0.024005">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="consistency[paper]" time="0.000628">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="consistency[ipopt]" time="0.003342">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="kkt_paper[paper]" time="0.000628">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="kkt_ipopt[ipopt]" time="0.003342">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="second_order[paper]" time="0.000628">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="second_order[ipopt]" time="0.003342">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="reference_agreement[ipopt+fatrop]" time="0.001492">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="best_known[best_known]" time="0.002322">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="consistency[paper]" time="0.001579">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="consistency[ipopt]" time="0.004033">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="kkt_paper[paper]" time="0.001579">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="kkt_ipopt[ipopt]" time="0.004033">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="second_order[paper]" time="0.001579">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="second_order[ipopt]" time="0.004033">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="reference_agreement[ipopt+fatrop]" time="0.001621">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="global_convex[paper]" time="0.001579">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="global_convex[ipopt]" time="0.004033">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="best_known[best_known]" time="0.002955">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="consistency[paper]" time="0.000184">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="consistency[ipopt]" time="0.003507">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="kkt_paper[paper]" time="0.000184">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="kkt_ipopt[ipopt]" time="0.003507">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="second_order[paper]" time="0.000184">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="second_order[ipopt]" time="0.003507">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="reference_agreement[ipopt+fatrop]" time="0.001554">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="best_known[best_known]" time="0.002402">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="consistency[paper]" time="0.000970">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="consistency[ipopt]" time="0.002594">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="kkt_paper[paper]" time="0.000970">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="kkt_ipopt[ipopt]" time="0.002594">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="second_order[paper]" time="0.000970">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="second_order[ipopt]" time="0.002594">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="reference_agreement[ipopt+fatrop]" time="0.001377">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="best_known[best_known]" time="0.001989">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="consistency[paper]" time="0.000830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="consistency[ipopt]" time="0.004722">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="kkt_paper[paper]" time="0.000830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="kkt_ipopt[ipopt]" time="0.004722">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="second_order[paper]" time="0.000830">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="second_order[ipopt]" time="0.004722">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="reference_agreement[ipopt+fatrop]" time="0.001841">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="best_known[best_known]" time="0.017949">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="consistency[paper]" time="0.001515">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="consistency[ipopt]" time="0.002259">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="kkt_paper[paper]" time="0.001515">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="kkt_ipopt[ipopt]" time="0.002259">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="second_order[paper]" time="0.001515">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="second_order[ipopt]" time="0.002259">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="reference_agreement[ipopt+fatrop]" time="0.000728">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="global_convex[paper]" time="0.001515">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="global_convex[ipopt]" time="0.002259">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="convex_cost_rtol convex_u_atol active" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="best_known[best_known]" time="0.001890">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="consistency[paper]" time="0.000566">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="consistency[ipopt]" time="0.002926">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="kkt_paper[paper]" time="0.000566">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="kkt_ipopt[ipopt]" time="0.002926">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="second_order[paper]" time="0.000566">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="second_order[ipopt]" time="0.002926">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="reference_agreement[ipopt+fatrop]" time="0.001322">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="best_known[best_known]" time="0.001766">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="consistency[paper]" time="0.000783">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="consistency[ipopt]" time="0.002426">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="kkt_paper[paper]" time="0.000783">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="kkt_ipopt[ipopt]" time="0.002426">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="second_order[paper]" time="0.000783">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="second_order[ipopt]" time="0.002426">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="reference_agreement[ipopt+fatrop]" time="0.000921">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="best_known[best_known]" time="0.001744">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="consistency[paper]" time="0.000344">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="consistency[ipopt]" time="0.003168">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="kkt_paper[paper]" time="0.000344">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="kkt_ipopt[ipopt]" time="0.003168">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="second_order[paper]" time="0.000344">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="second_order[ipopt]" time="0.003168">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="reference_agreement[ipopt+fatrop]" time="0.000998">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="best_known[best_known]" time="0.013585">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="consistency[paper]" time="0.003832">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="consistency[ipopt]" time="0.003489">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="kkt_paper[paper]" time="0.003832">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="kkt_ipopt[ipopt]" time="0.003489">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="second_order[paper]" time="0.003832">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="second_order[ipopt]" time="0.003489">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="reference_agreement[ipopt+fatrop]" time="0.001582">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="best_known[best_known]" time="0.002476">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="consistency[paper]" time="0.001559">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="consistency[ipopt]" time="0.005110">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="kkt_paper[paper]" time="0.001559">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="kkt_ipopt[ipopt]" time="0.005110">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="second_order[paper]" time="0.001559">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="second_order[ipopt]" time="0.005110">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="reference_agreement[ipopt+fatrop]" time="0.001791">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="best_known[best_known]" time="0.017524">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="consistency[paper]" time="0.000338">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="consistency[ipopt]" time="0.003853">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="kkt_paper[paper]" time="0.000338">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="kkt_ipopt[ipopt]" time="0.003853">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="second_order[paper]" time="0.000338">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="second_order[ipopt]" time="0.003853">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="reference_agreement[ipopt+fatrop]" time="0.001461">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="best_known[best_known]" time="0.002516">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="consistency[paper]" time="0.000914">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="consistency[ipopt]" time="0.003344">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="kkt_paper[paper]" time="0.000914">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="kkt_ipopt[ipopt]" time="0.003344">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="second_order[paper]" time="0.000914">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="second_order[ipopt]" time="0.003344">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="reference_agreement[ipopt+fatrop]" time="0.001145">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="best_known[best_known]" time="0.014758">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="double_integrator.di-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="consistency[paper]" time="0.000155">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="consistency[ipopt]" time="0.001995">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="kkt_paper[paper]" time="0.000155">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="kkt_ipopt[ipopt]" time="0.001995">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="second_order[paper]" time="0.000155">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="second_order[ipopt]" time="0.001995">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="reference_agreement[ipopt+fatrop]" time="0.001040">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="best_known[best_known]" time="0.001644">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="consistency[paper]" time="0.000202">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="consistency[ipopt]" time="0.003374">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="kkt_paper[paper]" time="0.000202">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="kkt_ipopt[ipopt]" time="0.003374">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="second_order[paper]" time="0.000202">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="second_order[ipopt]" time="0.003374">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="reference_agreement[ipopt+fatrop]" time="0.001540">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="best_known[best_known]" time="0.002586">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="consistency[paper]" time="0.000221">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="consistency[ipopt]" time="0.002835">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="kkt_paper[paper]" time="0.000221">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="kkt_ipopt[ipopt]" time="0.002835">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="second_order[paper]" time="0.000221">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="second_order[ipopt]" time="0.002835">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="reference_agreement[ipopt+fatrop]" time="0.001961">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="best_known[best_known]" time="0.002949">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="consistency[paper]" time="0.000225">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="consistency[ipopt]" time="0.004227">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="kkt_paper[paper]" time="0.000225">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="kkt_ipopt[ipopt]" time="0.004227">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="second_order[paper]" time="0.000225">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="second_order[ipopt]" time="0.004227">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="reference_agreement[ipopt+fatrop]" time="0.001686">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="best_known[best_known]" time="0.002877">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="consistency[paper]" time="0.000394">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="consistency[ipopt]" time="0.004480">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="kkt_paper[paper]" time="0.000394">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="kkt_ipopt[ipopt]" time="0.004480">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="second_order[paper]" time="0.000394">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="second_order[ipopt]" time="0.004480">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="reference_agreement[ipopt+fatrop]" time="0.001873">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="best_known[best_known]" time="0.002671">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="consistency[paper]" time="0.003471">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="consistency[ipopt]" time="0.005119">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="kkt_paper[paper]" time="0.003471">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="kkt_ipopt[ipopt]" time="0.005119">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="second_order[paper]" time="0.003471">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="second_order[ipopt]" time="0.005119">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="reference_agreement[ipopt+fatrop]" time="0.002182">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="best_known[best_known]" time="0.003613">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="consistency[paper]" time="0.000128">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="consistency[ipopt]" time="0.002823">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="kkt_paper[paper]" time="0.000128">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="kkt_ipopt[ipopt]" time="0.002823">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="second_order[paper]" time="0.000128">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="second_order[ipopt]" time="0.002823">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="reference_agreement[ipopt+fatrop]" time="0.001246">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="best_known[best_known]" time="0.002613">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="consistency[paper]" time="0.002331">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="consistency[ipopt]" time="0.003927">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="kkt_paper[paper]" time="0.002331">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="kkt_ipopt[ipopt]" time="0.003927">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="second_order[paper]" time="0.002331">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="second_order[ipopt]" time="0.003927">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="reference_agreement[ipopt+fatrop]" time="0.001600">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="best_known[best_known]" time="0.002907">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="consistency[paper]" time="0.000399">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="consistency[ipopt]" time="0.002168">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="kkt_paper[paper]" time="0.000399">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="kkt_ipopt[ipopt]" time="0.002168">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="second_order[paper]" time="0.000399">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="second_order[ipopt]" time="0.002168">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="reference_agreement[ipopt+fatrop]" time="0.000911">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="best_known[best_known]" time="0.002003">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="consistency[paper]" time="0.000318">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="consistency[ipopt]" time="0.003269">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="kkt_paper[paper]" time="0.000318">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="kkt_ipopt[ipopt]" time="0.003269">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="second_order[paper]" time="0.000318">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="second_order[ipopt]" time="0.003269">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="reference_agreement[ipopt+fatrop]" time="0.001560">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="best_known[best_known]" time="0.002322">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="consistency[paper]" time="0.000133">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="consistency[ipopt]" time="0.002694">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="kkt_paper[paper]" time="0.000133">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="kkt_ipopt[ipopt]" time="0.002694">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="second_order[paper]" time="0.000133">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="second_order[ipopt]" time="0.002694">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="reference_agreement[ipopt+fatrop]" time="0.001228">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="best_known[best_known]" time="0.001991">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="consistency[paper]" time="0.004253">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="consistency[ipopt]" time="0.003176">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="kkt_paper[paper]" time="0.004253">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="kkt_ipopt[ipopt]" time="0.003176">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="second_order[paper]" time="0.004253">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="second_order[ipopt]" time="0.003176">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="reference_agreement[ipopt+fatrop]" time="0.001696">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="best_known[best_known]" time="0.003095">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="consistency[paper]" time="0.000095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="consistency[ipopt]" time="0.003610">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="kkt_paper[paper]" time="0.000095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="kkt_ipopt[ipopt]" time="0.003610">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="second_order[paper]" time="0.000095">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="second_order[ipopt]" time="0.003610">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="reference_agreement[ipopt+fatrop]" time="0.000977">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="best_known[best_known]" time="0.011083">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="consistency[paper]" time="0.000540">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="consistency[ipopt]" time="0.003105">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="kkt_paper[paper]" time="0.000540">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="kkt_ipopt[ipopt]" time="0.003105">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="second_order[paper]" time="0.000540">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="second_order[ipopt]" time="0.003105">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="reference_agreement[ipopt+fatrop]" time="0.001582">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="best_known[best_known]" time="0.002441">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="consistency[paper]" time="0.000306">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="consistency[ipopt]" time="0.002142">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="kkt_paper[paper]" time="0.000306">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="kkt_ipopt[ipopt]" time="0.002142">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="second_order[paper]" time="0.000306">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="second_order[ipopt]" time="0.002142">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="reference_agreement[ipopt+fatrop]" time="0.001145">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="best_known[best_known]" time="0.001987">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="consistency[paper]" time="0.002244">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="consistency[ipopt]" time="0.004015">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="kkt_paper[paper]" time="0.002244">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="kkt_ipopt[ipopt]" time="0.004015">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="second_order[paper]" time="0.002244">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="second_order[ipopt]" time="0.004015">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="reference_agreement[ipopt+fatrop]" time="0.001195">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="best_known[best_known]" time="0.002316">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="consistency[paper]" time="0.000098">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="consistency[ipopt]" time="0.003140">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="kkt_paper[paper]" time="0.000098">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="kkt_ipopt[ipopt]" time="0.003140">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="second_order[paper]" time="0.000098">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="second_order[ipopt]" time="0.003140">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="reference_agreement[ipopt+fatrop]" time="0.001270">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="best_known[best_known]" time="0.002431">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="consistency[paper]" time="0.001308">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="consistency[ipopt]" time="0.003679">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="kkt_paper[paper]" time="0.001308">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="kkt_ipopt[ipopt]" time="0.003679">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="second_order[paper]" time="0.001308">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="second_order[ipopt]" time="0.003679">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="reference_agreement[ipopt+fatrop]" time="0.001950">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="best_known[best_known]" time="0.002391">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="consistency[paper]" time="0.000117">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="consistency[ipopt]" time="0.003451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="kkt_paper[paper]" time="0.000117">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="kkt_ipopt[ipopt]" time="0.003451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="second_order[paper]" time="0.000117">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="second_order[ipopt]" time="0.003451">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="reference_agreement[ipopt+fatrop]" time="0.001146">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="best_known[best_known]" time="0.012343">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="consistency[paper]" time="0.000585">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="consistency[ipopt]" time="0.002808">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="kkt_paper[paper]" time="0.000585">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="kkt_ipopt[ipopt]" time="0.002808">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="second_order[paper]" time="0.000585">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="second_order[ipopt]" time="0.002808">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="reference_agreement[ipopt+fatrop]" time="0.001541">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="best_known[best_known]" time="0.002608">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="3d.3d-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="consistency[paper]" time="0.002342">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="consistency[ipopt]" time="0.013543">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="kkt_paper[paper]" time="0.002342">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="kkt_ipopt[ipopt]" time="0.013543">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="second_order[paper]" time="0.002342">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="second_order[ipopt]" time="0.013543">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="reference_agreement[ipopt+fatrop]" time="0.007968">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="best_known[best_known]" time="0.425069">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="consistency[paper]" time="0.002589">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="consistency[ipopt]" time="0.007036">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="kkt_paper[paper]" time="0.002589">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="kkt_ipopt[ipopt]" time="0.007036">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="second_order[paper]" time="0.002589">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="second_order[ipopt]" time="0.007036">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="reference_agreement[ipopt+fatrop]" time="0.006591">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="best_known[best_known]" time="0.077328">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="consistency[paper]" time="0.000113">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="consistency[ipopt]" time="0.005895">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="kkt_paper[paper]" time="0.000113">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="kkt_ipopt[ipopt]" time="0.005895">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="second_order[paper]" time="0.000113">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="second_order[ipopt]" time="0.005895">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="reference_agreement[ipopt+fatrop]" time="0.004730">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="best_known[best_known]" time="0.025911">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="consistency[paper]" time="0.008709">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="consistency[ipopt]" time="0.010283">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="kkt_paper[paper]" time="0.008709">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="kkt_ipopt[ipopt]" time="0.010283">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="second_order[paper]" time="0.008709">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="second_order[ipopt]" time="0.010283">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="reference_agreement[ipopt+fatrop]" time="0.007876">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="best_known[best_known]" time="0.039493">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="stress.stress-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_safety[paper]" time="0.000045">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_safety[ipopt]" time="0.003032">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_timing[paper]" time="0.000045">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_timing[ipopt]" time="0.003032">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_agreement[paper]" time="0.000045">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig1" name="closed_loop_gap[paper]" time="0.000045">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_safety[paper]" time="0.000042">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_safety[ipopt]" time="0.003099">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_timing[paper]" time="0.000042">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_timing[ipopt]" time="0.003099">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_agreement[paper]" time="0.000042">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2a" name="closed_loop_gap[paper]" time="0.000042">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_safety[paper]" time="0.000059">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_safety[ipopt]" time="0.004218">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_timing[paper]" time="0.000059">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_timing[ipopt]" time="0.004218">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_agreement[paper]" time="0.000059">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig2b" name="closed_loop_gap[paper]" time="0.000059">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_safety[paper]" time="0.000044">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_safety[ipopt]" time="0.002659">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_timing[paper]" time="0.000044">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_timing[ipopt]" time="0.002659">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_agreement[paper]" time="0.000044">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_paper.cl-fig3" name="closed_loop_gap[paper]" time="0.000044">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_safety[paper]" time="0.000034">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_safety[ipopt]" time="0.002158">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_timing[paper]" time="0.000034">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_timing[ipopt]" time="0.002158">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_agreement[paper]" time="0.000034">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-000" name="closed_loop_gap[paper]" time="0.000034">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_safety[paper]" time="0.000033">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_safety[ipopt]" time="0.002555">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_timing[paper]" time="0.000033">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_timing[ipopt]" time="0.002555">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_agreement[paper]" time="0.000033">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-001" name="closed_loop_gap[paper]" time="0.000033">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_safety[paper]" time="0.000182">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_safety[ipopt]" time="0.003310">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_timing[paper]" time="0.000182">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_timing[ipopt]" time="0.003310">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_agreement[paper]" time="0.000182">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-002" name="closed_loop_gap[paper]" time="0.000182">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_safety[paper]" time="0.000053">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_safety[ipopt]" time="0.002961">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_timing[paper]" time="0.000053">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_timing[ipopt]" time="0.002961">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_agreement[paper]" time="0.000053">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-003" name="closed_loop_gap[paper]" time="0.000053">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_safety[paper]" time="0.000039">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_safety[ipopt]" time="0.002217">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_timing[paper]" time="0.000039">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_timing[ipopt]" time="0.002217">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_agreement[paper]" time="0.000039">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-004" name="closed_loop_gap[paper]" time="0.000039">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_safety[paper]" time="0.000102">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_safety[ipopt]" time="0.002460">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_timing[paper]" time="0.000102">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_timing[ipopt]" time="0.002460">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_agreement[paper]" time="0.000102">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-005" name="closed_loop_gap[paper]" time="0.000102">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_safety[paper]" time="0.000047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_safety[ipopt]" time="0.003486">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_timing[paper]" time="0.000047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_timing[ipopt]" time="0.003486">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_agreement[paper]" time="0.000047">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-006" name="closed_loop_gap[paper]" time="0.000047">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_safety[paper]" time="0.000051">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_safety[ipopt]" time="0.002654">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_timing[paper]" time="0.000051">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_timing[ipopt]" time="0.002654">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_agreement[paper]" time="0.000051">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-007" name="closed_loop_gap[paper]" time="0.000051">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_safety[paper]" time="0.000230">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_safety[ipopt]" time="0.003236">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_timing[paper]" time="0.000230">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_timing[ipopt]" time="0.003236">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_agreement[paper]" time="0.000230">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-008" name="closed_loop_gap[paper]" time="0.000230">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_safety[paper]" time="0.000046">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_safety[ipopt]" time="0.003268">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_timing[paper]" time="0.000046">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_timing[ipopt]" time="0.003268">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_agreement[paper]" time="0.000046">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-009" name="closed_loop_gap[paper]" time="0.000046">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_safety[paper]" time="0.000119">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_safety[ipopt]" time="0.003073">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_timing[paper]" time="0.000119">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_timing[ipopt]" time="0.003073">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_agreement[paper]" time="0.000119">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-010" name="closed_loop_gap[paper]" time="0.000119">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_safety[paper]" time="0.000103">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_safety[ipopt]" time="0.002930">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_timing[paper]" time="0.000103">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_timing[ipopt]" time="0.002930">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_agreement[paper]" time="0.000103">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_random.cl-random-011" name="closed_loop_gap[paper]" time="0.000103">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="consistency[paper]" time="0.000231">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="consistency[ipopt]" time="0.001904">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="kkt_paper[paper]" time="0.000231">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="kkt_ipopt[ipopt]" time="0.001904">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="second_order[paper]" time="0.000231">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="second_order[ipopt]" time="0.001904">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="reference_agreement[ipopt+fatrop]" time="0.000911">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="best_known[best_known]" time="0.001403">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-000" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="consistency[paper]" time="0.000306">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="consistency[ipopt]" time="0.003310">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="kkt_paper[paper]" time="0.000306">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="kkt_ipopt[ipopt]" time="0.003310">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="second_order[paper]" time="0.000306">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="second_order[ipopt]" time="0.003310">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="reference_agreement[ipopt+fatrop]" time="0.001436">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="best_known[best_known]" time="0.002727">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-001" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="consistency[paper]" time="0.000441">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="consistency[ipopt]" time="0.010214">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="kkt_paper[paper]" time="0.000441">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="kkt_ipopt[ipopt]" time="0.010214">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="second_order[paper]" time="0.000441">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="second_order[ipopt]" time="0.010214">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="reference_agreement[ipopt+fatrop]" time="0.002854">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="best_known[best_known]" time="0.022491">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-002" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="consistency[paper]" time="0.000528">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="consistency[ipopt]" time="0.003269">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="kkt_paper[paper]" time="0.000528">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="kkt_ipopt[ipopt]" time="0.003269">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="second_order[paper]" time="0.000528">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="second_order[ipopt]" time="0.003269">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="reference_agreement[ipopt+fatrop]" time="0.001827">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="best_known[best_known]" time="0.040762">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-003" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="consistency[paper]" time="0.000546">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="consistency[ipopt]" time="0.002600">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="kkt_paper[paper]" time="0.000546">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="kkt_ipopt[ipopt]" time="0.002600">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="second_order[paper]" time="0.000546">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="second_order[ipopt]" time="0.002600">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="reference_agreement[ipopt+fatrop]" time="0.001103">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="best_known[best_known]" time="0.019085">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-004" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="consistency[paper]" time="0.000860">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="consistency[ipopt]" time="0.004200">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="kkt_paper[paper]" time="0.000860">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="kkt_ipopt[ipopt]" time="0.004200">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="second_order[paper]" time="0.000860">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="second_order[ipopt]" time="0.004200">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="reference_agreement[ipopt+fatrop]" time="0.001396">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="best_known[best_known]" time="0.001744">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-005" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="consistency[paper]" time="0.000269">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="consistency[ipopt]" time="0.002910">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="kkt_paper[paper]" time="0.000269">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="kkt_ipopt[ipopt]" time="0.002910">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="second_order[paper]" time="0.000269">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="second_order[ipopt]" time="0.002910">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="reference_agreement[ipopt+fatrop]" time="0.001187">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="best_known[best_known]" time="0.001695">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-006" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="consistency[paper]" time="0.000308">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="consistency[ipopt]" time="0.003565">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="kkt_paper[paper]" time="0.000308">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="kkt_ipopt[ipopt]" time="0.003565">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="second_order[paper]" time="0.000308">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="second_order[ipopt]" time="0.003565">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="reference_agreement[ipopt+fatrop]" time="0.001526">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="best_known[best_known]" time="0.026179">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-007" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="consistency[paper]" time="0.000528">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="consistency[ipopt]" time="0.006466">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="kkt_paper[paper]" time="0.000528">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="kkt_ipopt[ipopt]" time="0.006466">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="second_order[paper]" time="0.000528">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="second_order[ipopt]" time="0.006466">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="reference_agreement[ipopt+fatrop]" time="0.002164">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="best_known[best_known]" time="0.032204">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-008" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="consistency[paper]" time="0.000232">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="consistency[ipopt]" time="0.002234">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="kkt_paper[paper]" time="0.000232">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="kkt_ipopt[ipopt]" time="0.002234">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="second_order[paper]" time="0.000232">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="second_order[ipopt]" time="0.002234">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="reference_agreement[ipopt+fatrop]" time="0.000993">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="best_known[best_known]" time="0.001776">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-009" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="consistency[paper]" time="0.000255">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="consistency[ipopt]" time="0.004612">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="kkt_paper[paper]" time="0.000255">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="kkt_ipopt[ipopt]" time="0.004612">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="second_order[paper]" time="0.000255">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="second_order[ipopt]" time="0.004612">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="reference_agreement[ipopt+fatrop]" time="0.001404">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="best_known[best_known]" time="0.018001">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-010" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="consistency[paper]" time="0.000242">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="consistency[ipopt]" time="0.004069">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="kkt_paper[paper]" time="0.000242">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="kkt_ipopt[ipopt]" time="0.004069">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="second_order[paper]" time="0.000242">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="second_order[ipopt]" time="0.004069">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="reference_agreement[ipopt+fatrop]" time="0.001490">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="best_known[best_known]" time="0.034338">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-011" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="consistency[paper]" time="0.001085">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="consistency[ipopt]" time="0.003178">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="kkt_paper[paper]" time="0.001085">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="kkt_ipopt[ipopt]" time="0.003178">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="second_order[paper]" time="0.001085">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="second_order[ipopt]" time="0.003178">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="reference_agreement[ipopt+fatrop]" time="0.001321">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="best_known[best_known]" time="0.002361">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-012" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="consistency[paper]" time="0.002885">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="consistency[ipopt]" time="0.004695">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="kkt_paper[paper]" time="0.002885">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="kkt_ipopt[ipopt]" time="0.004695">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="second_order[paper]" time="0.002885">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="second_order[ipopt]" time="0.004695">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="reference_agreement[ipopt+fatrop]" time="0.001842">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="best_known[best_known]" time="0.037714">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-013" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="consistency[paper]" time="0.001073">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="consistency[ipopt]" time="0.003889">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="kkt_paper[paper]" time="0.001073">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="kkt_ipopt[ipopt]" time="0.003889">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="second_order[paper]" time="0.001073">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="second_order[ipopt]" time="0.003889">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="reference_agreement[ipopt+fatrop]" time="0.001780">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="best_known[best_known]" time="0.015576">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-014" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="consistency[paper]" time="0.000512">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="consistency[ipopt]" time="0.004194">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="kkt_paper[paper]" time="0.000512">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="kkt_ipopt[ipopt]" time="0.004194">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="second_order[paper]" time="0.000512">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="second_order[ipopt]" time="0.004194">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="reference_agreement[ipopt+fatrop]" time="0.001429">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="best_known[best_known]" time="0.011795">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-015" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="consistency[paper]" time="0.000790">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="consistency[ipopt]" time="0.004847">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="kkt_paper[paper]" time="0.000790">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="kkt_ipopt[ipopt]" time="0.004847">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="second_order[paper]" time="0.000790">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="second_order[ipopt]" time="0.004847">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="reference_agreement[ipopt+fatrop]" time="0.001813">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="best_known[best_known]" time="0.002255">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-016" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="consistency[paper]" time="0.000999">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="consistency[ipopt]" time="0.003280">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="kkt_paper[paper]" time="0.000999">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="kkt_ipopt[ipopt]" time="0.003280">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="second_order[paper]" time="0.000999">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="second_order[ipopt]" time="0.003280">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="reference_agreement[ipopt+fatrop]" time="0.001309">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="best_known[best_known]" time="0.012658">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-017" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="consistency[paper]" time="0.000221">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="consistency[ipopt]" time="0.005562">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="kkt_paper[paper]" time="0.000221">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="kkt_ipopt[ipopt]" time="0.005562">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="second_order[paper]" time="0.000221">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="second_order[ipopt]" time="0.005562">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="reference_agreement[ipopt+fatrop]" time="0.002358">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="best_known[best_known]" time="0.058454">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-018" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="consistency[paper]" time="0.001010">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="consistency[ipopt]" time="0.007693">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="kkt_paper[paper]" time="0.001010">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="kkt_ipopt[ipopt]" time="0.007693">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="second_order[paper]" time="0.001010">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="second_order[ipopt]" time="0.007693">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="reference_agreement[ipopt+fatrop]" time="0.002665">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="best_known[best_known]" time="0.038224">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-019" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="consistency[paper]" time="0.000277">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="consistency[ipopt]" time="0.002498">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="kkt_paper[paper]" time="0.000277">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="kkt_ipopt[ipopt]" time="0.002498">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="second_order[paper]" time="0.000277">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="second_order[ipopt]" time="0.002498">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="reference_agreement[ipopt+fatrop]" time="0.001052">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="best_known[best_known]" time="0.001986">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-020" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="consistency[paper]" time="0.000304">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="consistency[ipopt]" time="0.003741">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="kkt_paper[paper]" time="0.000304">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="kkt_ipopt[ipopt]" time="0.003741">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="second_order[paper]" time="0.000304">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="second_order[ipopt]" time="0.003741">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="reference_agreement[ipopt+fatrop]" time="0.001875">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="best_known[best_known]" time="0.019019">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-021" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="consistency[paper]" time="0.000925">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="consistency[ipopt]" time="0.004076">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="kkt_paper[paper]" time="0.000925">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="kkt_ipopt[ipopt]" time="0.004076">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="second_order[paper]" time="0.000925">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="second_order[ipopt]" time="0.004076">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="reference_agreement[ipopt+fatrop]" time="0.001457">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="best_known[best_known]" time="0.015871">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-022" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="consistency[paper]" time="0.001826">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="consistency[ipopt]" time="0.004689">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="kkt_paper[paper]" time="0.001826">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="kkt_ipopt[ipopt]" time="0.004689">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="second_order[paper]" time="0.001826">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="second_order[ipopt]" time="0.004689">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="reference_agreement[ipopt+fatrop]" time="0.004160">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="best_known[best_known]" time="0.055538">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-023" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="consistency[paper]" time="0.000653">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="consistency[ipopt]" time="0.008091">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="kkt_paper[paper]" time="0.000653">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="kkt_ipopt[ipopt]" time="0.008091">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="second_order[paper]" time="0.000653">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="second_order[ipopt]" time="0.008091">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="reference_agreement[ipopt+fatrop]" time="0.002477">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="best_known[best_known]" time="0.040982">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-024" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="consistency[paper]" time="0.008064">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="consistency[ipopt]" time="0.003069">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="kkt_paper[paper]" time="0.008064">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="kkt_ipopt[ipopt]" time="0.003069">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="second_order[paper]" time="0.008064">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="second_order[ipopt]" time="0.003069">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="reference_agreement[ipopt+fatrop]" time="0.001177">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="best_known[best_known]" time="0.001655">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-025" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="consistency[paper]" time="0.000583">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="consistency[ipopt]" time="0.004385">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="kkt_paper[paper]" time="0.000583">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="kkt_ipopt[ipopt]" time="0.004385">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="second_order[paper]" time="0.000583">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="second_order[ipopt]" time="0.004385">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="reference_agreement[ipopt+fatrop]" time="0.001540">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="best_known[best_known]" time="0.002652">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-026" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="consistency[paper]" time="0.000206">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="consistency[ipopt]" time="0.002261">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="kkt_paper[paper]" time="0.000206">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="kkt_ipopt[ipopt]" time="0.002261">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="second_order[paper]" time="0.000206">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="second_order[ipopt]" time="0.002261">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="reference_agreement[ipopt+fatrop]" time="0.000969">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="best_known[best_known]" time="0.001910">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-027" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="consistency[paper]" time="0.000459">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="consistency[ipopt]" time="0.010307">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="kkt_paper[paper]" time="0.000459">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="kkt_ipopt[ipopt]" time="0.010307">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="second_order[paper]" time="0.000459">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="second_order[ipopt]" time="0.010307">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="reference_agreement[ipopt+fatrop]" time="0.002269">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="best_known[best_known]" time="0.045206">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-028" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="consistency[paper]" time="0.000496">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="consistency[ipopt]" time="0.002838">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="kkt_paper[paper]" time="0.000496">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="kkt_ipopt[ipopt]" time="0.002838">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="second_order[paper]" time="0.000496">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="second_order[ipopt]" time="0.002838">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="reference_agreement[ipopt+fatrop]" time="0.001342">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="best_known[best_known]" time="0.064980">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-029" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="consistency[paper]" time="0.001128">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="consistency[ipopt]" time="0.003449">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="kkt_paper[paper]" time="0.001128">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="kkt_ipopt[ipopt]" time="0.003449">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="second_order[paper]" time="0.001128">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="second_order[ipopt]" time="0.003449">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="reference_agreement[ipopt+fatrop]" time="0.001570">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="best_known[best_known]" time="0.003312">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-poly-030" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="consistency[paper]" time="0.002074">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="consistency[ipopt]" time="0.003462">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="kkt_paper[paper]" time="0.002074">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="kkt_ipopt[ipopt]" time="0.003462">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="second_order[paper]" time="0.002074">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="second_order[ipopt]" time="0.003462">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="reference_agreement[ipopt+fatrop]" time="0.001694">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="best_known[best_known]" time="0.016126">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-poly-031" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="consistency[paper]" time="0.000617">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="consistency[ipopt]" time="0.003996">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="kkt_paper[paper]" time="0.000617">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="kkt_ipopt[ipopt]" time="0.003996">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="second_order[paper]" time="0.000617">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="second_order[ipopt]" time="0.003996">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="reference_agreement[ipopt+fatrop]" time="0.002165">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="best_known[best_known]" time="0.003714">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-poly-032" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="consistency[paper]" time="0.000220">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="consistency[ipopt]" time="0.005774">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="kkt_paper[paper]" time="0.000220">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="kkt_ipopt[ipopt]" time="0.005774">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="second_order[paper]" time="0.000220">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="second_order[ipopt]" time="0.005774">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="reference_agreement[ipopt+fatrop]" time="0.002234">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="best_known[best_known]" time="0.027983">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle-033" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="consistency[paper]" time="0.000897">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="consistency[ipopt]" time="0.014789">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="kkt_paper[paper]" time="0.000897">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="kkt_ipopt[ipopt]" time="0.014789">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="second_order[paper]" time="0.000897">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="second_order[ipopt]" time="0.014789">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="reference_agreement[ipopt+fatrop]" time="0.002161">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="best_known[best_known]" time="0.034009">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-unicycle_acc-034" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="consistency[paper]" time="0.000290">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="consistency[ipopt]" time="0.003859">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="cost_rtol state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="kkt_paper[paper]" time="0.000290">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="pg_inf bound active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="kkt_ipopt[ipopt]" time="0.003859">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="stationarity feasibility bound complementarity multiplier_sign" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="second_order[paper]" time="0.000290">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="second_order[ipopt]" time="0.003859">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="hessian weak_multiplier active active_product active_max" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="agreement[both]" time="0.000000">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="reference_agreement[ipopt+fatrop]" time="0.001663">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="agree_cost_rtol agree_state_atol" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="best_known[best_known]" time="0.002282">
      <properties>
        <property name="role" value="best_known" />
        <property name="tolerances" value="max_starts search_time_s" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="optimality_gap[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="optimality_gap[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="tolerance" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="timing[paper]" time="0.000000">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="nonlinear.nl-bicycle-035" name="timing[ipopt]" time="0.000000">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_safety[paper]" time="0.000139">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_safety[ipopt]" time="0.004036">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_timing[paper]" time="0.000139">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_timing[ipopt]" time="0.004036">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_agreement[paper]" time="0.000139">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-000" name="closed_loop_gap[paper]" time="0.000139">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_safety[paper]" time="0.000058">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_safety[ipopt]" time="0.003276">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_timing[paper]" time="0.000058">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_timing[ipopt]" time="0.003276">
      <properties>
        <property name="role" value="reference" />
        <property name="tolerances" value="realtime_factor" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_agreement[paper]" time="0.000058">
      <properties>
        <property name="role" value="both" />
        <property name="tolerances" value="agree_state_atol closed_loop_cost_rtol stay_cost_rtol" />
      </properties>
    </testcase>
    <testcase classname="closed_loop_unicycle.cl-unicycle-001" name="closed_loop_gap[paper]" time="0.000058">
      <properties>
        <property name="role" value="audited" />
        <property name="tolerances" value="closed_loop_tolerance" />
      </properties>
    </testcase>
    <testcase classname="(suite).(suite)" name="gap_policy[paper]" time="0.000000">
      <properties>
        <property name="role" value="suite" />
        <property name="tolerances" value="share share_margin" />
      </properties>
    </testcase>
  </testsuite>
</testsuites>