# The study's last step on Kubernetes, applied once job/glider-study is complete:
#
#   kubectl wait --for=condition=complete --timeout=24h job/glider-study
#   kubectl apply -f scripts/k8s/merge-job.yaml
#   kubectl logs job/glider-merge
#
# `fmu-runner merge` checks the shared folder against the plan, lists missing and failed cases by
# id (and then fails), and writes the combined summary.csv, byte-identical to a single-machine run.
apiVersion: batch/v1
kind: Job
metadata:
  name: glider-merge
  labels:
    app.kubernetes.io/name: glider-study
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: fmu-runner:0.1.0     # your image: fmu-runner + FMU + scenario
          command: [fmu-runner, merge, /study/scenario.yaml, --out, /results/study]
          resources:
            requests:
              cpu: "1"
              memory: 512Mi
          volumeMounts:
            - name: results
              mountPath: /results
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: glider-results
